#include <scriptmotion/output/formats.hpp>
#include <scriptmotion/output/usd.hpp>

#include <array>

namespace scriptmotion {
namespace {

std::unique_ptr<Writer> make_csv(std::ostream& out, const WriterContext& c) {
    return make_delimited_writer(out, c.text, ',');
}
std::unique_ptr<Writer> make_tsv(std::ostream& out, const WriterContext& c) {
    return make_delimited_writer(out, c.text, '\t');
}
std::unique_ptr<Writer> make_json(std::ostream& out, const WriterContext& c) {
    return make_json_writer(out, c.text, c.info);
}
std::unique_ptr<Writer> make_jsonl(std::ostream& out, const WriterContext& c) {
    return make_json_lines_writer(out, c.text);
}
std::unique_ptr<Writer> make_npy(std::ostream& out, const WriterContext& c) {
    return make_npy_writer(out, c.text, c.rows.value());  // needs_rows: the caller knows the count
}
std::unique_ptr<Writer> make_gltf(std::ostream& out, const WriterContext& c) {
    GltfOptions options = c.gltf;
    options.binary = false;
    return make_gltf_writer(out, c.motion, options, c.info);
}
std::unique_ptr<Writer> make_glb(std::ostream& out, const WriterContext& c) {
    GltfOptions options = c.gltf;
    options.binary = true;
    return make_gltf_writer(out, c.motion, options, c.info);
}
std::unique_ptr<Writer> make_usda(std::ostream& out, const WriterContext& c) {
    return make_usda_writer(out, c.motion, c.info);
}

// The glTF writer keeps every key until finish(), so it does not stream; npy's header holds
// the row count, so it cannot answer a co-process either.
constexpr std::array<OutputFormat, 8> kFormats = {{
    // name, extensions, streams, keyframes, needs_rows, binary, make
    {"csv", {"csv", ""}, true, false, false, false, make_csv},
    {"tsv", {"tsv", ""}, true, false, false, false, make_tsv},
    {"json", {"json", ""}, true, false, false, false, make_json},
    {"jsonl", {"jsonl", ""}, true, false, false, false, make_jsonl},
    {"npy", {"npy", ""}, false, false, true, true, make_npy},
    {"gltf", {"gltf", ""}, false, true, false, true, make_gltf},
    {"glb", {"glb", ""}, false, true, false, true, make_glb},
    {"usda", {"usda", ""}, false, true, false, false, make_usda},  // eval writes it from the scene (eval_usd)
}};

}  // namespace

std::span<const OutputFormat> output_formats() { return kFormats; }

const OutputFormat& default_output_format() { return kFormats.front(); }

const OutputFormat* find_output_format(std::string_view name) {
    for (const OutputFormat& format : kFormats)
        if (format.name == name) return &format;
    return nullptr;
}

const OutputFormat& output_format_of_path(std::string_view path) {
    const auto dot = path.find_last_of('.');
    if (dot == std::string_view::npos || path.find('/', dot) != std::string_view::npos) return default_output_format();
    const std::string_view extension = path.substr(dot + 1);
    for (const OutputFormat& format : kFormats)
        for (const std::string_view e : format.extensions)
            if (!e.empty() && e == extension) return format;
    return default_output_format();
}

std::string output_format_names(std::string_view separator, std::string_view last) {
    std::string names;
    for (std::size_t i = 0; i < kFormats.size(); ++i) {
        if (i > 0) names.append(i + 1 == kFormats.size() ? last : separator);
        names.append(kFormats[i].name);
    }
    return names;
}

}  // namespace scriptmotion
