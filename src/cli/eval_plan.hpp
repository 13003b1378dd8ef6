#pragma once
// eval's options read and checked once (plan_eval) into typed values: what to sample, the
// frame, the step of --velocity step, the format as its registry entry, the writer's and the
// glTF writer's options. Nothing after plan_eval reads an option string.

#include "eval_command.hpp"
#include "output_file.hpp"

#include <scriptmotion/base/units.hpp>
#include <scriptmotion/output/formats.hpp>
#include <scriptmotion/output/gltf.hpp>
#include <scriptmotion/output/writers.hpp>
#include <scriptmotion/sampling/sampling.hpp>
#include <scriptmotion/scene/scene_sampling.hpp>

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace scriptmotion::cli {

/// Which times eval samples: one of --at, --samples, --dt or --rate, --times, --tolerance.
struct SampleRequest {
    enum class Kind { at, samples, every, times, tolerance } kind = Kind::samples;
    std::vector<double> at;      ///< Kind::at: the times as given, before the range check
    std::size_t samples = 0;     ///< Kind::samples
    double dt = 0;               ///< Kind::every: --dt, or 1/--rate
    double per_second = 0;       ///< Kind::every: --rate, or 1/--dt (USD's timeCodesPerSecond)
    std::string every_option;    ///< Kind::every: "--dt" or "--rate", for messages
    std::string times;           ///< Kind::times: the file, "-" for standard input
    double tolerance = 0;        ///< Kind::tolerance (glTF)
};

/// Everything eval does, as typed values.
struct EvalPlan {
    std::string spec, output;
    std::vector<OutputFile::Input> inputs;  ///< the files eval reads (the spec, the --times file), which -o may not replace
    std::vector<std::string> overrides;     ///< --set KEY.PATH=VALUE, applied as the spec is read
    SampleRequest request;
    std::optional<double> from, to;
    OutsideRange outside = OutsideRange::error;
    std::optional<SceneFrame> frame;  ///< --frame; none: not given (the world's)
    std::optional<std::string> body;  ///< --body's name, looked up once the scene is built
    std::optional<double> step;       ///< the step H of --velocity step; none: exact velocities
    std::string implicit_step_name;   ///< "the step --dt" when H is the sampling step, for messages; empty for --step
    const OutputFormat* format = nullptr;
    WriterOptions text;                      ///< columns, precision, body frame (lengths: see length_unit)
    std::optional<LengthUnit> length_unit;   ///< --length-unit
    GltfOptions gltf;                        ///< with a format with keyframes
    double max_samples = 1e8;
    bool verbose = false;
    std::optional<bool> progress;  ///< --progress or --no-progress (progress_line.hpp)

    bool keyframes() const { return format->keyframes; }
    /// The rows a sample time writes, which --max-samples counts: a body's (glTF: one per time).
    std::size_t rows_per_time(std::size_t bodies) const { return keyframes() && !usd() ? 1 : bodies; }
    /// --format usda: written from the scene's stage (eval_usd).
    bool usd() const { return format == find_output_format("usda"); }
};

/// Reads and checks eval's options (exit status 2 for a combination that does not apply),
/// before the spec is read.
EvalPlan plan_eval(const EvalOptions& options);

}  // namespace scriptmotion::cli
