// The writer of one body's states as a stage (output/usd.hpp): it keeps the keys until finish().

#include "output/usd/usd_keys.hpp"

#include <scriptmotion/output/usd.hpp>

#include <ostream>

namespace scriptmotion {
namespace {

class UsdaWriter final : public Writer {
public:
    UsdaWriter(std::ostream& out, const Motion& motion, const DocumentInfo& info)
        : out_(out), stage_(usd::stage_metadata(motion.length_unit(), false, 60)) {
        UsdBody body;
        body.prim = usd_prim_name(info.name);
        stage_.bodies.push_back(std::move(body));
    }
    void write(const State& state, std::size_t /*body*/) override {  // one body's states
        check_usd_key_count(stage_.bodies.front().time_codes.size() + 1);
        usd::append_key(stage_.bodies.front(), stage_.time_codes_per_second, LengthConversion(), state.time, state);
    }
    void flush() override { out_.flush(); }
    void finish() override {
        usd::set_time_range(stage_);
        write_usda(out_, stage_);
    }

private:
    std::ostream& out_;
    UsdStage stage_;
};

}  // namespace

std::unique_ptr<Writer> make_usda_writer(std::ostream& out, const Motion& motion, const DocumentInfo& info) {
    return std::make_unique<UsdaWriter>(out, motion, info);
}

}  // namespace scriptmotion
