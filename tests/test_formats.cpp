// The format registry and the column schema (formats.hpp, columns.hpp): each row's factory makes
// a writer of its format; the extension rule; and the lists that are written out by hand
// elsewhere (the completion script, the man page's --format line, eval's help and messages)
// agree with the registry and the schema.

#include "test_support.hpp"

#include <scriptmotion/base/units.hpp>
#include <scriptmotion/compare/output_table.hpp>
#include <scriptmotion/output/columns.hpp>
#include <scriptmotion/output/formats.hpp>
#include <scriptmotion/sampling/sampling.hpp>

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include <regex>
#include <set>
#include <sstream>

using namespace scriptmotion;
using namespace scriptmotion::test;

namespace {

std::vector<std::string> registry_names() {
    std::vector<std::string> names;
    for (const OutputFormat& format : output_formats()) names.emplace_back(format.name);
    return names;
}

std::vector<std::string> words(const std::string& text) {
    std::vector<std::string> out;
    std::istringstream in(text);
    for (std::string word; in >> word;) out.push_back(word);
    return out;
}

std::string source_file(const std::string& relative) {
    const std::string text = read_file(std::filesystem::path(SCRIPTMOTION_SOURCE_DIR) / relative);
    REQUIRE(!text.empty());
    return text;
}

// The first match of `pattern`'s group 1 in text.
std::string captured(const std::string& text, const std::string& pattern) {
    std::smatch match;
    REQUIRE_MESSAGE(std::regex_search(text, match, std::regex(pattern)), pattern);
    return match[1].str();
}

}  // namespace

TEST_CASE("formats: names are unique, csv is the default, find_output_format finds each row") {
    const auto names = registry_names();
    CHECK(std::set<std::string>(names.begin(), names.end()).size() == names.size());
    CHECK(default_output_format().name == "csv");
    CHECK(&default_output_format() == &output_formats().front());
    for (const OutputFormat& format : output_formats()) {
        CHECK(find_output_format(format.name) == &format);
        CHECK(static_cast<bool>(format.make));
        CHECK(!format.extensions[0].empty());
    }
    CHECK(find_output_format("CSV") == nullptr);
    CHECK(find_output_format("") == nullptr);
    CHECK(find_output_format("gltf ") == nullptr);
}

TEST_CASE("formats: the extension of -o chooses the format; anything else is the default") {
    for (const OutputFormat& format : output_formats()) {
        for (const std::string_view extension : format.extensions) {
            if (extension.empty()) continue;
            const std::string e(extension);
            CHECK(&output_format_of_path("out." + e) == &format);
            CHECK(&output_format_of_path("a.b/c.d/out." + e) == &format);
            CHECK(&output_format_of_path("dir." + e + "/out") == &default_output_format());
            CHECK(&output_format_of_path("out." + e + ".bak") == &default_output_format());
        }
    }
    for (const char* path : {"", "out", "-", "out.", "out.CSV", "out.txt", ".", "/"})
        CHECK(&output_format_of_path(path) == &default_output_format());
}

TEST_CASE("formats: output_format_names lists every name in order") {
    std::string expected;
    const auto names = registry_names();
    for (std::size_t i = 0; i < names.size(); ++i) expected += (i == 0 ? "" : i + 1 == names.size() ? " | " : "; ") + names[i];
    CHECK(output_format_names("; ", " | ") == expected);
}

TEST_CASE("formats: each factory writes its format (text formats read back as that format)") {
    const Motion motion = motion_from_yaml(kConstantSpeedSpec);
    const WriterOptions text;
    const GltfOptions gltf;
    DocumentInfo info;
    info.name = motion.name();
    info.t0 = motion.start_time();
    info.t1 = motion.end_time();
    const SampleTimes times = SampleTimes::evenly(info.t0, info.t1, 5);
    for (const OutputFormat& format : output_formats()) {
        CAPTURE(format.name);
        std::ostringstream out;
        auto writer = format.make(out, {motion, text, gltf, info, times.size()});
        REQUIRE(writer);
        Sampler(motion).run(times, *writer);
        writer->finish();
        const std::string bytes = out.str();
        if (format.name == "usda") {
            CHECK(bytes.rfind("#usda 1.0\n", 0) == 0);
        } else if (format.keyframes) {
            // glTF as JSON, or the GLB container (magic "glTF").
            const bool binary = bytes.rfind("glTF", 0) == 0;
            CHECK(binary == (format.name == "glb"));
            if (!binary) CHECK(nlohmann::json::parse(bytes).at("asset").at("version") == "2.0");
        } else {
            const OutputTable table = parse_output_table(bytes, "out");
            CHECK(format_name(table.format) == format.name);
            CHECK(table.rows() == times.size());
            CHECK(table.columns == text.columns);
        }
    }
}

TEST_CASE("formats: every format eval's output reader tells apart is a registry name") {
    for (const TableFormat f :
         {TableFormat::csv, TableFormat::tsv, TableFormat::json, TableFormat::jsonl, TableFormat::npy}) {
        const OutputFormat* format = find_output_format(format_name(f));
        REQUIRE(format != nullptr);
        CHECK(!format->keyframes);
    }
}

TEST_CASE("formats: the bash completion lists the registry's formats and the schema's columns and groups") {
    const std::string script = source_file("scripts/completion/scriptmotion.bash");
    CHECK(words(captured(script, R"re(--format\)\s+COMPREPLY=\(\$\(compgen -W "([^"]*)")re")) == registry_names());
    std::string groups;
    for (const ColumnGroup& group : column_groups()) groups.append(" ").append(group.key);
    CHECK(words(captured(script, R"re(local columns="([^"]*)")re")) == words(column_names(" ") + groups));
    CHECK(words(captured(script, R"re(--length-unit\)\s+COMPREPLY=\(\$\(compgen -W "([^"]*)")re")) ==
          words(length_unit_names(" ", " ")));
}

TEST_CASE("formats: the man page's --format line lists the registry's formats, the default marked") {
    const std::string page = source_file("man/scriptmotion.1");
    // .BI \-\-format " F"  then  .BR csv " (default), " tsv ", " ... ;
    const std::string line = captured(page, R"re(\.BI \\-\\-format " F"\n\.BR ([^\n]*)\n)re");
    std::vector<std::string> names;
    std::vector<std::string> between;
    for (std::size_t at = 0; at < line.size();) {
        if (line[at] == ' ') {
            ++at;
        } else if (line[at] == '"') {
            const std::size_t close = line.find('"', at + 1);
            REQUIRE(close != std::string::npos);
            between.push_back(line.substr(at + 1, close - at - 1));
            at = close + 1;
        } else {
            const std::size_t end = std::min(line.find(' ', at), line.size());
            names.push_back(line.substr(at, end - at));
            at = end;
        }
    }
    REQUIRE(!names.empty());
    if (names.back() == ";") names.pop_back();  // the sentence goes on
    CHECK(names == registry_names());
    REQUIRE(!between.empty());
    CHECK(between.front() == " (default), ");  // after the first name, which is the default
}

TEST_CASE("formats: eval's help and its unknown-format message come from the registry") {
    const CommandResult help = run_cli("eval --help");
    CHECK(help.status == 0);
    CHECK(help.out.find(output_format_names(", ", " or ") + " (default from -o's extension, else " +
                        std::string(default_output_format().name) + ")") != std::string::npos);
    const CommandResult unknown = run_cli("eval - --dt 1 --format yaml", kConstantSpeedSpec);
    CHECK(unknown.status == 2);
    CHECK(unknown.out.empty());
    CHECK(unknown.err == "scriptmotion: error: --format: unknown format 'yaml' (expected " +
                             output_format_names(", ", " or ") + ")\n");
}

TEST_CASE("columns: names and lookups agree; groups are contiguous components named after their key") {
    CHECK(kColumnCount == words(column_names(" ")).size());
    for (std::size_t i = 0; i < kColumnCount; ++i) {
        const auto column = static_cast<Column>(i);
        CHECK(find_column(column_name(column)) == column);
    }
    CHECK(!find_column("p"));
    CHECK(!find_column(""));
    std::size_t grouped = 0;
    for (const ColumnGroup& group : column_groups()) {
        const std::string suffixes = group.size == 4 ? "wxyz" : "xyz";
        REQUIRE(group.size == suffixes.size());
        for (std::size_t k = 0; k < group.size; ++k) {
            CHECK(column_name(group.component(k)) == std::string(group.key) + suffixes[k]);
            CHECK(group_of(group.component(k)) == &group);
            ++grouped;
        }
        CHECK(!find_column(group.key));  // a key is never also a column name
    }
    for (const Column c : {Column::t, Column::s, Column::u, Column::speed}) CHECK(group_of(c) == nullptr);
    CHECK(grouped + 4 == kColumnCount);
}
