#include <scriptmotion/output/writers.hpp>

#include "base/json_string.hpp"
#include "output/row_formatter.hpp"

#include <algorithm>
#include <cmath>
#include <ostream>
#include <stdexcept>
#include <string>
#include <vector>

namespace scriptmotion {
namespace {

// One key of a sample object: its text up to the first number, and which row values follow.
struct Item {
    std::string prefix;                 // ,"p":[   or   "t":
    std::vector<std::size_t> values;    // indices into RowFormatter::values()
    bool array = false;
};

std::vector<Item> sample_layout(const std::vector<Column>& columns) {
    auto position = [&](Column c) -> std::ptrdiff_t {
        for (std::size_t i = 0; i < columns.size(); ++i)
            if (columns[i] == c) return static_cast<std::ptrdiff_t>(i);
        return -1;
    };
    std::vector<Item> items;
    std::vector<const ColumnGroup*> written;
    for (std::size_t i = 0; i < columns.size(); ++i) {
        Item item;
        const std::string comma = items.empty() ? "" : ",";
        const ColumnGroup* group = group_of(columns[i]);
        bool whole = group != nullptr;
        if (group != nullptr)
            for (std::size_t k = 0; k < group->size; ++k) whole = whole && position(group->component(k)) >= 0;
        if (whole) {
            if (std::find(written.begin(), written.end(), group) != written.end()) continue;
            written.push_back(group);
            item.prefix = comma + "\"" + group->key + "\":[";
            item.array = true;
            for (std::size_t k = 0; k < group->size; ++k)
                item.values.push_back(static_cast<std::size_t>(position(group->component(k))));
        } else {
            item.prefix = comma + "\"" + column_name(columns[i]) + "\":";
            item.values.push_back(i);
        }
        items.push_back(std::move(item));
    }
    return items;
}

class JsonWriter final : public Writer {
public:
    // info == nullptr: JSON Lines.
    JsonWriter(std::ostream& out, const WriterOptions& options, const DocumentInfo* info)
        : out_(out), buffer_(out), row_(options), items_(sample_layout(options.columns)), document_(info != nullptr) {
        for (const BodyInfo& body : options.bodies) body_keys_.push_back("\"body\":" + json_string(body.name) + ",");
        if (!document_) return;
        // nlohmann only escapes the name; numbers go through write_number, as in CSV.
        const std::string name = json_string(info->name);
        buffer_.append("{\"scriptmotion\":1,\"name\":");
        buffer_.append(name.c_str());
        buffer_.append(",\"t0\":");
        number(info->t0);
        buffer_.append(",\"t1\":");
        number(info->t1);
        if (!options.bodies.empty()) write_bodies(options);
        buffer_.append(",\"samples\":[\n");
    }
    void write(const State& state, std::size_t body) override {
        if (body_keys_.empty()) return sample(state, nullptr);
        check_body_index(body, body_keys_.size());
        sample(state, &body_keys_[body]);
    }
    void finish() override {
        if (document_) buffer_.append("]}\n");
        flush();
    }
    void flush() override { buffer_.drain(); out_.flush(); }

private:
    // ,"bodies":[{"name":..,"parent":..,"look_at":..},..] on the document's first line.
    void write_bodies(const WriterOptions& options) {
        const auto name_or_null = [&](const std::string& name) {
            buffer_.append(name.empty() ? "null" : json_string(name).c_str());
        };
        buffer_.append(",\"bodies\":[");
        for (std::size_t i = 0; i < options.bodies.size(); ++i) {
            const BodyInfo& body = options.bodies[i];
            buffer_.append(i > 0 ? ",{\"name\":" : "{\"name\":");
            buffer_.append(json_string(body.name).c_str());
            buffer_.append(",\"parent\":");
            name_or_null(body.parent);
            buffer_.append(",\"look_at\":");
            if (body.look_at_point) {
                const Vec3& p = *body.look_at_point;
                buffer_.put('[');
                number(options.lengths(p.x));
                buffer_.put(',');
                number(options.lengths(p.y));
                buffer_.put(',');
                number(options.lengths(p.z));
                buffer_.put(']');
            } else {
                name_or_null(body.look_at_body);
            }
            buffer_.put('}');
        }
        buffer_.put(']');
    }

    void sample(const State& state, const std::string* body_key) {
        const auto& values = row_.values(state);
        if (document_ && count_ > 0) buffer_.put(',');
        buffer_.put('{');
        if (body_key != nullptr) buffer_.append(body_key->c_str());
        for (const Item& item : items_) {
            buffer_.append(item.prefix.c_str());
            for (std::size_t k = 0; k < item.values.size(); ++k) {
                if (k > 0) buffer_.put(',');
                number(values[item.values[k]]);
            }
            if (item.array) buffer_.put(']');
        }
        buffer_.append("}\n");
        ++count_;
    }

    void number(double value) {
        if (std::isfinite(value)) {
            buffer_.number(value, row_.precision());
        } else {
            buffer_.append("null");  // JSON has no NaN or infinity
        }
    }

    std::ostream& out_;
    OutputBuffer buffer_;
    RowFormatter row_;
    std::vector<Item> items_;
    bool document_;
    std::vector<std::string> body_keys_;  // "body":"NAME", per body: a scene's first key
    std::size_t count_ = 0;
};

}  // namespace

std::unique_ptr<Writer> make_json_lines_writer(std::ostream& out, const WriterOptions& options) {
    return std::make_unique<JsonWriter>(out, options, nullptr);
}

std::unique_ptr<Writer> make_json_writer(std::ostream& out, const WriterOptions& options, const DocumentInfo& info) {
    return std::make_unique<JsonWriter>(out, options, &info);
}

}  // namespace scriptmotion
