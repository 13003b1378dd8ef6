// scriptmotion._scriptmotion: the library's motion, sampled into NumPy arrays. The package's
// __init__.py adds load()/loads() around _loads (the file read in Python, its text kept for
// pickling), the exception classes and the warnings.
//
// Values are the library's own: sample() runs the CLI's Sampler (sign-continuous quaternions)
// over the times, so the arrays equal what `scriptmotion eval` prints for the same times, bit
// for bit; Scene.sample() runs the CLI's SceneSampler (every body, one kept), as `eval SCENE
// --body NAME` does. The GIL is released while sampling and writing.

#include <scriptmotion/base/number_format.hpp>
#include <scriptmotion/base/text_quote.hpp>
#include <scriptmotion/scene/body_lookup.hpp>
#include <scriptmotion/base/units.hpp>
#include <scriptmotion/scriptmotion.hpp>
#include <scriptmotion/output/gltf.hpp>
#include <scriptmotion/output/usd.hpp>
#include <scriptmotion/sampling/state_columns.hpp>
#include <scriptmotion/scene/body_lookup.hpp>
#include <scriptmotion/scene/scene_sampling.hpp>
#include <scriptmotion/summary/summary_json.hpp>
#include <scriptmotion/summary/timing_report.hpp>
#include <scriptmotion/scene/scene.hpp>

#include "batch.hpp"
#include "spec_origin.hpp"

#include <nanobind/nanobind.h>
#include <nanobind/ndarray.h>
#include <nanobind/stl/optional.h>
#include <nanobind/stl/pair.h>
#include <nanobind/stl/map.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <utility>
#include <sys/mman.h>
#include <cstddef>
#include <fstream>
#include <map>
#include <sstream>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace nb = nanobind;
using namespace nb::literals;

namespace scriptmotion::python {
namespace {

using Array = nb::ndarray<nb::numpy, double>;
using Times = nb::ndarray<const double, nb::ndim<1>, nb::c_contig, nb::device::cpu>;

// A float64 buffer that becomes a NumPy array's memory (the array frees it). A large one is
// aligned to 2 MiB and asks for transparent huge pages: the first writes to fresh memory then
// take one page fault per 2 MiB instead of per 4 KiB, which is most of the cost of filling it.
class Buffer {
public:
    explicit Buffer(std::size_t size) {
        const std::size_t bytes = std::max<std::size_t>(size, 1) * sizeof(double);
        if (bytes >= kHugePage) {
            const std::size_t rounded = (bytes + kHugePage - 1) / kHugePage * kHugePage;
            data_ = static_cast<double*>(std::aligned_alloc(kHugePage, rounded));
            if (data_) ::madvise(data_, rounded, MADV_HUGEPAGE);  // a hint: without it, 4 KiB pages
        } else {
            data_ = static_cast<double*>(std::malloc(bytes));
        }
        if (!data_) throw std::bad_alloc();
    }
    Buffer(const Buffer&) = delete;
    Buffer& operator=(const Buffer&) = delete;
    ~Buffer() { std::free(data_); }
    double* data() { return data_; }
    Array release(std::initializer_list<std::size_t> shape) {
        double* data = std::exchange(data_, nullptr);
        nb::capsule owner(data, [](void* p) noexcept { std::free(p); });
        return Array(data, shape, owner);
    }

private:
    static constexpr std::size_t kHugePage = std::size_t{1} << 21;
    double* data_ = nullptr;
};

Vec3 vec3(const double* in) { return {in[0], in[1], in[2]}; }

Array small_array(const double* values, std::size_t size) {
    Buffer buffer(size);
    for (std::size_t i = 0; i < size; ++i) buffer.data()[i] = values[i];
    return buffer.release({size});
}
Array array_of(const Vec3& v) {
    const double values[] = {v.x, v.y, v.z};
    return small_array(values, 3);
}
Array array_of(const Quat& q) {
    const double values[] = {q.w, q.x, q.y, q.z};
    return small_array(values, 4);
}

// The arrays of Samples: structure of arrays, one row per time.
struct Samples {
    Array t, position, velocity, acceleration, orientation, angular_velocity, angular_acceleration, distance,
        path_parameter;
    bool body_frame = false;
    std::size_t size() const { return t.shape(0); }
    State state(std::size_t k) const {
        State s;
        s.time = t.data()[k];
        s.position = vec3(position.data() + 3 * k);
        s.velocity = vec3(velocity.data() + 3 * k);
        s.acceleration = vec3(acceleration.data() + 3 * k);
        const double* q = orientation.data() + 4 * k;
        s.orientation = {q[0], q[1], q[2], q[3]};
        s.angular_velocity = vec3(angular_velocity.data() + 3 * k);
        s.angular_acceleration = vec3(angular_acceleration.data() + 3 * k);
        s.distance = distance.data()[k];
        s.path_parameter = path_parameter.data()[k];
        return s;
    }
};

// Any 1-D array-like of numbers as contiguous float64 (NumPy converts; no copy when it already is).
Times as_times(nb::handle times) {
    const nb::object array =
        nb::module_::import_("numpy").attr("ascontiguousarray")(times, "dtype"_a = "float64");
    if (nb::cast<int>(array.attr("ndim")) != 1) throw std::invalid_argument("times must be a 1-D array of times");
    return nb::cast<Times>(array);
}

// A Python callable told progress(done, total) with the GIL held: at the end, and before it at
// most 10 times a second (the library tells every block of work).
class CallbackProgress final : public Progress {
public:
    explicit CallbackProgress(nb::handle callback) : callback_(nb::borrow(callback)) {}
    void advance(double done, double total) override {
        const auto now = std::chrono::steady_clock::now();
        if (done < total && told_ && now - last_ < std::chrono::milliseconds(100)) return;
        told_ = true;
        last_ = now;
        nb::gil_scoped_acquire held;
        callback_(done, total);
    }
    /// This, or null for None (no progress told).
    Progress* get() { return callback_.is_none() ? nullptr : this; }

private:
    nb::object callback_;
    std::chrono::steady_clock::time_point last_;
    bool told_ = false;
};

// A loaded motion and what its load warned about.
struct PyMotion {
    Motion motion;
    std::vector<std::string> warnings;
    SourceMap source;  // where the spec's keys are, for located errors after the load
    SpecOrigin origin;  // what it was built from, for pickling
};

PyMotion make_motion(const Spec& spec) {
    PyMotion m{build_motion(spec), {}, spec.source, {}};
    for (const Diagnostic& d : m.motion.warnings()) m.warnings.push_back(d.format());
    return m;
}

// The states at `times` (each checked to be in the motion's time range first), in the order
// given, sign-continuous as the CLI's.
// velocity "step": the velocities of the step [t, t + step] (scriptmotion(1) STEP VELOCITIES).
std::optional<double> step_of(const std::string& velocity, std::optional<double> step, std::optional<double> dt) {
    if (velocity != "exact" && velocity != "step") throw std::invalid_argument("velocity must be 'exact' or 'step'");
    return velocity_step(velocity == "step" ? Velocities::step : Velocities::exact, step, dt);
}

// The columns of a Samples being filled, row by row (the CLI's --body-frame applied here).
class Columns {
public:
    Columns(std::size_t n, bool body_frame)
        : n_(n), body_frame_(body_frame), t_(n), p_(3 * n), v_(3 * n), a_(3 * n), q_(4 * n), w_(3 * n),
          alpha_(3 * n), s_(n), u_(n) {}
    void put_row(std::size_t k, const State& state) { put_state_row(pointers(), k, state, body_frame_); }
    StateColumns pointers() {
        return {t_.data(), p_.data(), v_.data(), a_.data(), q_.data(), w_.data(), alpha_.data(), s_.data(), u_.data()};
    }
    Samples release() {
        const std::size_t n = n_;
        return {t_.release({n}),        p_.release({n, 3}), v_.release({n, 3}),     a_.release({n, 3}),
                q_.release({n, 4}),     w_.release({n, 3}), alpha_.release({n, 3}), s_.release({n}),
                u_.release({n}),        body_frame_};
    }

private:
    std::size_t n_;
    bool body_frame_;
    Buffer t_, p_, v_, a_, q_, w_, alpha_, s_, u_;
};

Samples sample(const Motion& motion, const double* times, std::size_t n, bool body_frame,
               std::optional<double> step) {
    Columns columns(n, body_frame);
    {
        nb::gil_scoped_release released;
        sample_into(motion, {times, n}, step, body_frame, columns.pointers());
    }
    return columns.release();
}

Samples sample_times(const Motion& motion, const SampleTimes& plan, bool body_frame, std::optional<double> step) {
    std::vector<double> times(plan.size());
    for (std::size_t k = 0; k < times.size(); ++k) times[k] = plan[k];
    return sample(motion, times.data(), times.size(), body_frame, step);
}

// The most samples one call makes: 2^32 rows are 800 GB of arrays already.
constexpr double kMaxSamples = 4294967296.0;

// The times of `eval --dt`, dt checked and their count bounded.
SampleTimes every_dt(const TimeWindow& w, double dt) {
    if (!(dt > 0) || !std::isfinite(dt)) throw std::invalid_argument("dt must be positive and finite");
    if (!(SampleTimes::count_every(w.t0, w.t1, dt) <= kMaxSamples)) {
        throw std::invalid_argument("dt = " + number_text(dt) + " asks for more than " + number_text(kMaxSamples) +
                                    " samples");
    }
    return SampleTimes::every(w.t0, w.t1, dt);
}

Samples sample_dt(const Motion& motion, double dt, std::optional<double> start, std::optional<double> end,
                  bool body_frame, const std::string& velocity, std::optional<double> step) {
    const SampleTimes times = every_dt(checked_window(motion.time_range(), "the motion's", start, end), dt);
    return sample_times(motion, times, body_frame, step_of(velocity, step, dt));
}

// The count of `eval --samples N`, checked.
std::size_t sample_count_of(long long n) {
    if (n < 2 || static_cast<double>(n) > kMaxSamples) {
        throw std::invalid_argument("n = " + std::to_string(n) + " must be between 2 and " + number_text(kMaxSamples));
    }
    return static_cast<std::size_t>(n);
}

Samples sample_count(const Motion& motion, long long n, std::optional<double> start, std::optional<double> end,
                     bool body_frame, const std::string& velocity, std::optional<double> step) {
    const std::size_t count = sample_count_of(n);
    const TimeWindow w = checked_window(motion.time_range(), "the motion's", start, end);
    return sample_times(motion, SampleTimes::evenly(w.t0, w.t1, count), body_frame,
                        step_of(velocity, step, std::nullopt));
}

// A loaded scene and what its load warned about; each body's key paths are kept for the
// located errors of Scene.motion(name).summary().
struct PyScene {
    Scene scene;
    std::vector<std::string> warnings;
    std::vector<SourceMap> sources;  // body i's motion's
    SpecOrigin origin;  // what it was built from, for pickling
};

PyScene make_scene(const SceneSpec& spec) {
    PyScene s{build_scene(spec), {}, {}, {}};
    for (const Diagnostic& d : s.scene.warnings()) s.warnings.push_back(d.format());
    for (const BodySpec& body : spec.bodies) s.sources.push_back(body.motion.source);
    return s;
}

// sample()'s body: a name, or none for a scene of one body.
std::size_t chosen_body(const Scene& scene, const std::optional<std::string>& name) {
    if (name) return body_index(scene, *name);
    if (scene.size() == 1) return 0;
    throw std::invalid_argument("the scene has " + std::to_string(scene.size()) + " bodies: give body=NAME (bodies: " +
                                body_names(scene) + ")");
}

SceneFrame frame_of(const std::string& frame) {
    if (frame == "world") return SceneFrame::world;
    if (frame == "parent") return SceneFrame::parent;
    throw std::invalid_argument("frame must be 'world' or 'parent'");
}

// Body `body`'s states at `times` as `eval SCENE --body NAME` gives them: the scene sampled in
// order (every body, as the CLI's SceneRun does), that body's state kept.
Samples sample_scene(const Scene& scene, std::size_t body, SceneFrame frame, const double* times, std::size_t n,
                     bool body_frame, std::optional<double> step) {
    Columns columns(n, body_frame);
    {
        nb::gil_scoped_release released;
        const TimeWindow range = scene.time_range();
        for (std::size_t k = 0; k < n; ++k) {
            if (!(times[k] >= range.t0 && times[k] <= range.t1)) {  // throws, saying why, unless at an end
                time_in_range(range, "the scene's", times[k], OutsideRange::error, "times[" + std::to_string(k) + "]");
            }
        }
        SceneSampler sampler(scene, frame, step);
        std::vector<State> states(scene.size());
        for (std::size_t k = 0; k < n; ++k) {
            sampler.next(times[k], states);
            columns.put_row(k, states[body]);
        }
    }
    return columns.release();
}

Samples sample_scene_times(const Scene& scene, std::size_t body, SceneFrame frame, const SampleTimes& plan,
                           bool body_frame, std::optional<double> step) {
    std::vector<double> times(plan.size());
    for (std::size_t k = 0; k < times.size(); ++k) times[k] = plan[k];
    return sample_scene(scene, body, frame, times.data(), times.size(), body_frame, step);
}

TimeWindow scene_window(const Scene& scene, std::optional<double> start, std::optional<double> end) {
    return checked_window(scene.time_range(), "the scene's", start, end);
}

// Every body's state at t, by name in the file's order (Scene::at: no sign continuity).
nb::dict scene_at(const Scene& scene, double t, SceneFrame frame) {
    t = time_in_range(scene.time_range(), "the scene's", t, OutsideRange::error, "t");
    std::vector<State> world(scene.size()), own(scene.size());
    {
        nb::gil_scoped_release released;
        if (frame == SceneFrame::world) {
            scene.at(t, world);
        } else {
            std::vector<SampleHint> hints(scene.size());
            scene.at(t, world, own, hints);
        }
    }
    nb::dict states;
    for (std::size_t i = 0; i < scene.size(); ++i) {
        states[nb::cast(scene.body(i).name)] = nb::cast(frame == SceneFrame::world ? world[i] : own[i]);
    }
    return states;
}

// The rows as `scriptmotion eval --format csv` writes them (the values already in the frame
// the arrays hold, so no --body-frame again).
void write_csv(const Samples& samples, const std::string& path, std::optional<std::string> columns, int precision) {
    WriterOptions options;
    if (columns) options.columns = parse_columns(*columns);
    options.precision = precision;
    nb::gil_scoped_release released;
    std::ofstream out(path, std::ios::binary | std::ios::trunc);
    if (!out) throw std::runtime_error(path + ": cannot open for writing");
    const auto writer = make_delimited_writer(out, options, ',');
    for (std::size_t k = 0; k < samples.size(); ++k) writer->write(samples.state(k), 0);
    writer->finish();
    out.close();
    if (!out) throw std::runtime_error(path + ": cannot write");
}

// What `info --json` prints, as a dict; a motion too large to summarise is the CLI's located error.
nb::object summary(const PyMotion& p, nb::handle progress) {
    std::string json;
    CallbackProgress told(progress);
    {
        nb::gil_scoped_release released;
        try {
            json = summary_json(p.motion.name(), summarize(p.motion, told.get()));
        } catch (const SummaryTooLarge& e) {
            p.source.fail(e.key_path(), e.what());
        }
    }
    return nb::module_::import_("json").attr("loads")(json);
}

// What `info --json` reports of a fastest timing (its "limits" object), as a dict; None for
// another timing form.
nb::object timing_report_dict(const PyMotion& p) {
    std::optional<TimingReport> report;
    {
        nb::gil_scoped_release released;
        report = timing_report(p.motion);
    }
    if (!report) return nb::none();
    return nb::module_::import_("json").attr("loads")(timing_report_json(*report));
}

// A glTF 2.0 asset as `eval --format gltf|glb` writes it: keys at the times of --dt, or chosen
// for a tolerance (--tolerance); returns what --verbose reports.
std::map<std::string, double> write_gltf_file(const Motion& motion, const std::string& path, std::optional<double> dt,
                                              std::optional<double> tolerance, std::optional<double> start,
                                              std::optional<double> end, std::optional<bool> binary,
                                              const std::string& interpolation, bool mesh,
                                              std::optional<double> mesh_size, bool path_line, const std::string& up,
                                              std::size_t max_keys) {
    if (dt.has_value() == tolerance.has_value()) throw std::invalid_argument("give one of dt and tolerance");
    if (tolerance && !(*tolerance > 0 && std::isfinite(*tolerance))) {
        throw std::invalid_argument("tolerance must be positive and finite");
    }
    if (interpolation != "cubic" && interpolation != "linear") {
        throw std::invalid_argument("interpolation must be 'cubic' or 'linear'");
    }
    if (up != "y" && up != "z") throw std::invalid_argument("up must be 'y' or 'z'");
    if (mesh_size && !(*mesh_size > 0 && std::isfinite(*mesh_size))) {
        throw std::invalid_argument("mesh_size must be positive and finite");
    }
    GltfOptions options;
    options.binary = binary ? *binary : path.size() >= 4 && path.compare(path.size() - 4, 4, ".glb") == 0;
    options.interpolation = interpolation == "linear" ? GltfInterpolation::linear : GltfInterpolation::cubic;
    options.mesh = mesh;
    if (mesh_size) options.mesh_size = *mesh_size;
    options.path_line = path_line;
    options.z_up = up == "z";
    const TimeWindow w = checked_window(motion.time_range(), "the motion's", start, end);
    const DocumentInfo info{motion.name(), w.t0, w.t1};
    GltfReport report;
    {
        nb::gil_scoped_release released;
        std::ostringstream out;  // whole, so that a failure leaves no file behind
        if (tolerance) {
            const GltfKeys keys = gltf_keys_within(motion, w.t0, w.t1, *tolerance, options.interpolation,
                                                   std::clamp<std::size_t>(max_keys, 2, kMaxGltfKeys));
            write_gltf(out, motion, keys, options, info);
            report = keys.report;
        } else {
            const SampleTimes times = every_dt(w, *dt);
            check_gltf_key_count(times.size());
            const auto writer = make_gltf_writer(out, motion, options, info);
            Sampler(motion).run(times, *writer);
            writer->finish();
            report = writer->report();
        }
        std::ofstream file(path, std::ios::binary | std::ios::trunc);
        const std::string bytes = std::move(out).str();
        file.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
        file.close();
        if (!file) throw std::runtime_error(path + ": cannot write");
    }
    return {{"keys", static_cast<double>(report.keys)},
            {"position_error", report.position_error},
            {"position_error_time", report.position_error_time},
            {"rotation_error", report.rotation_error},
            {"rotation_error_time", report.rotation_error_time},
            {"time_offset", report.time_offset}};
}

// What eval's USD options give (scriptmotion(1) USD), as Python passes them; one of dt, rate,
// samples and tolerance.
struct UsdArguments {
    std::optional<double> dt, rate;
    std::optional<long long> samples;
    std::optional<double> tolerance, start, end;
    std::string velocity = "exact";
    std::optional<double> step;
    std::string up = "y";
    bool mesh = true;
    std::optional<double> mesh_size;
    std::optional<std::string> length_unit;
    std::size_t max_keys = kMaxUsdKeys;
};

// The stage of `eval --format usda` with these options, written to `path`: the same bytes.
void write_usd_file(const Scene& scene, const std::string& path, const UsdArguments& a, std::optional<std::size_t> body,
                    SceneFrame frame, nb::handle progress) {
    const int given = a.dt.has_value() + a.rate.has_value() + a.samples.has_value() + a.tolerance.has_value();
    if (given != 1) throw std::invalid_argument("give one of dt, rate, samples and tolerance");
    if (a.rate && !(*a.rate > 0 && std::isfinite(*a.rate))) throw std::invalid_argument("rate must be positive and finite");
    if (a.tolerance && !(*a.tolerance > 0 && std::isfinite(*a.tolerance))) {
        throw std::invalid_argument("tolerance must be positive and finite");
    }
    if (a.up != "y" && a.up != "z") throw std::invalid_argument("up must be 'y' or 'z'");
    if (a.mesh_size && !(*a.mesh_size > 0 && std::isfinite(*a.mesh_size))) {
        throw std::invalid_argument("mesh_size must be positive and finite");
    }
    if (frame == SceneFrame::parent && !body) throw std::invalid_argument("frame='parent' needs body=NAME");
    UsdOptions options;
    options.body = body;
    options.frame = frame;
    options.z_up = a.up == "z";
    options.mesh = a.mesh;
    options.mesh_size = a.mesh_size.value_or(0);
    if (a.length_unit) {
        options.length_unit = find_length_unit(*a.length_unit);
        if (!options.length_unit) throw std::invalid_argument("length_unit must be one of " + length_unit_names(", ", " or "));
    }
    // The sampling step and timeCodesPerSecond of --dt and --rate (a step of 1/rate).
    const std::optional<double> every = a.dt ? a.dt : a.rate ? std::optional(1 / *a.rate) : std::nullopt;
    if (every) options.time_codes_per_second = a.rate ? *a.rate : 1 / *a.dt;
    options.step = step_of(a.velocity, a.step, every);
    if (options.step) SceneSampler(scene, SceneFrame::world, options.step);  // checks the step against the range
    const TimeWindow w = checked_window(scene.time_range(), scene.time_range_name(), a.start, a.end);
    const SampleTimes times = every ? every_dt(w, *every)
                              : a.samples ? SampleTimes::evenly(w.t0, w.t1, sample_count_of(*a.samples))
                                          : SampleTimes::listed({});
    CallbackProgress told(progress);
    nb::gil_scoped_release released;
    const UsdStage stage = a.tolerance ? usd_stage_within(scene, w.t0, w.t1, *a.tolerance,
                                                          std::clamp<std::size_t>(a.max_keys, 2, kMaxUsdKeys), options,
                                                          told.get())
                                       : usd_stage_at(scene, times, options, told.get());
    std::ostringstream out;  // whole, so that a failure leaves no file behind
    write_usda(out, stage);
    std::ofstream file(path, std::ios::binary | std::ios::trunc);
    const std::string bytes = std::move(out).str();
    file.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
    file.close();
    if (!file) throw std::runtime_error(path + ": cannot write");
}

// scripts/bench-python's baselines: the seconds the library's batch call (Sampler::sample, as
// sample() uses) takes for these states in C++ alone, without the arrays: into fresh memory
// (allocated in the timing, as sample()'s arrays are), and again into the same, warm buffer.
std::pair<double, double> time_states(const Motion& motion, const double* times, std::size_t n) {
    nb::gil_scoped_release released;
    using Clock = std::chrono::steady_clock;
    const auto seconds = [](Clock::time_point since) {
        return std::chrono::duration<double>(Clock::now() - since).count();
    };
    auto start = Clock::now();
    std::unique_ptr<State[]> states(new State[n]);
    Sampler(motion).sample({times, n}, {states.get(), n});
    const double fresh = seconds(start);
    start = Clock::now();
    Sampler(motion).sample({times, n}, {states.get(), n});
    return {fresh, seconds(start)};
}

// SpecError and InputError as the package's exception classes (defined in __init__.py).
void translate_exceptions(const std::exception_ptr& p, void*) {
    try {
        std::rethrow_exception(p);
    } catch (const SpecError& e) {
        const Diagnostic& d = e.diagnostic();
        const nb::object type = nb::module_::import_("scriptmotion").attr("SpecError");
        const nb::object error = type(e.what(), d.file, d.where.line > 0 ? nb::cast(d.where.line) : nb::none(),
                                      d.where.line > 0 ? nb::cast(d.where.column) : nb::none(),
                                      d.key_path.empty() ? nb::none() : nb::cast(d.key_path));
        PyErr_SetObject(type.ptr(), error.ptr());
    } catch (const InputError& e) {
        PyErr_SetString(PyExc_OSError, e.what());
    }
}

}  // namespace
}  // namespace scriptmotion::python
namespace scriptmotion::python {
namespace {

// Pickling (the state of each class, rebuilt bit for bit), the reprs, _origin and sample_many:
// added to the classes NB_MODULE binds, through their type objects.
void bind_distribution(nb::module_& m) {
    const auto method = [](nb::handle cls, const char* name, auto&& f) {
        nb::setattr(cls, name, nb::cpp_function(std::forward<decltype(f)>(f), nb::scope(cls), nb::is_method(), nb::name(name)));
    };
    const auto origin = [](const SpecOrigin& o) {
        return nb::make_tuple(nb::bytes(o.text.data(), o.text.size()), o.name, o.overrides, o.body);
    };
    nb::setattr(nb::type<PyMotion>(), "_origin", nb::module_::import_("builtins").attr("property")(
        nb::cpp_function([origin](const PyMotion& p) { return origin(p.origin); })));
    nb::setattr(nb::type<PyScene>(), "_origin", nb::module_::import_("builtins").attr("property")(
        nb::cpp_function([origin](const PyScene& p) { return origin(p.origin); })));
    method(nb::type<PyMotion>(), "__repr__", [](const PyMotion& p) {
        return "Motion(name=" + quote_text(p.motion.name()) + ", time=[" + number_text(p.motion.start_time()) + ", " +
               number_text(p.motion.end_time()) + "], file=" + quote_text(p.origin.name) +
               (p.origin.body ? ", body=" + quote_text(*p.origin.body) : "") + ")";
    });
    method(nb::type<Samples>(), "__repr__", [](const Samples& s) {
        const std::size_t n = s.size();
        return "Samples(rows=" + std::to_string(n) +
               (n ? ", t=[" + number_text(s.t.data()[0]) + ", " + number_text(s.t.data()[n - 1]) + "]" : "") +
               (s.body_frame ? ", body_frame=True" : "") + ")";
    });
    method(nb::type<Samples>(), "__getstate__", [](const Samples& s) {
        return nb::make_tuple(s.t, s.position, s.velocity, s.acceleration, s.orientation, s.angular_velocity,
                              s.angular_acceleration, s.distance, s.path_parameter, s.body_frame);
    });
    method(nb::type<Samples>(), "__setstate__", [](Samples& s, const nb::tuple& state) {
        const auto array = [&](std::size_t i) { return nb::cast<Array>(state[i]); };
        new (&s) Samples{array(0), array(1), array(2), array(3), array(4), array(5), array(6), array(7), array(8),
                         nb::cast<bool>(state[9])};
    });
    method(nb::type<State>(), "__getstate__", [](const State& s) {
        const auto v = [](const Vec3& x) { return nb::make_tuple(x.x, x.y, x.z); };
        return nb::make_tuple(s.time, v(s.position), v(s.velocity), v(s.acceleration),
                              nb::make_tuple(s.orientation.w, s.orientation.x, s.orientation.y, s.orientation.z),
                              v(s.angular_velocity), v(s.angular_acceleration), s.distance, s.path_parameter);
    });
    method(nb::type<State>(), "__setstate__", [](State& s, const nb::tuple& state) {
        const auto v = [&](std::size_t i) {
            const nb::tuple x = nb::cast<nb::tuple>(state[i]);
            return Vec3{nb::cast<double>(x[0]), nb::cast<double>(x[1]), nb::cast<double>(x[2])};
        };
        const nb::tuple q = nb::cast<nb::tuple>(state[4]);
        new (&s) State{};
        s.time = nb::cast<double>(state[0]);
        s.position = v(1), s.velocity = v(2), s.acceleration = v(3);
        s.orientation = {nb::cast<double>(q[0]), nb::cast<double>(q[1]), nb::cast<double>(q[2]), nb::cast<double>(q[3])};
        s.angular_velocity = v(5), s.angular_acceleration = v(6);
        s.distance = nb::cast<double>(state[7]);
        s.path_parameter = nb::cast<double>(state[8]);
    });
    m.def(
        "_sample_many",
        [](const std::vector<const PyMotion*>& motions, nb::handle times, bool body_frame, const std::string& velocity,
           std::optional<double> step, unsigned threads) {
            std::vector<const Motion*> of;
            for (const PyMotion* p : motions) of.push_back(&p->motion);
            return sample_many(of, times, body_frame, step_of(velocity, step, std::nullopt), threads);
        },
        "motions"_a, "times"_a, nb::kw_only(), "body_frame"_a = false, "velocity"_a = "exact", "step"_a = nb::none(),
        "threads"_a = 0);
}

}  // namespace
}  // namespace scriptmotion::python

NB_MODULE(_scriptmotion, m) {
    using namespace scriptmotion;
    using namespace scriptmotion::python;
    m.doc() = "The C++ core of scriptmotion (use the package scriptmotion, not this module).";
    m.attr("__version__") = kVersion;
    m.attr("SPEC_FORMAT_VERSION") = kSpecFormatVersion;
    nb::register_exception_translator(translate_exceptions);

    nb::class_<State>(m, "State", "The state of the body at one time; vectors in the world frame.")
        .def_ro("time", &State::time, "t")
        .def_prop_ro("position", [](const State& s) { return array_of(s.position); }, nb::rv_policy::automatic, "r(t), shape (3,)")
        .def_prop_ro("velocity", [](const State& s) { return array_of(s.velocity); }, nb::rv_policy::automatic, "v(t), shape (3,)")
        .def_prop_ro("acceleration", [](const State& s) { return array_of(s.acceleration); }, nb::rv_policy::automatic, "a(t), shape (3,)")
        .def_prop_ro("orientation", [](const State& s) { return array_of(s.orientation); }, nb::rv_policy::automatic,
                     "q(t), body to world, (w, x, y, z), unit")
        .def_prop_ro("angular_velocity", [](const State& s) { return array_of(s.angular_velocity); }, nb::rv_policy::automatic,
                     "omega(t), world frame, shape (3,)")
        .def_prop_ro("angular_acceleration", [](const State& s) { return array_of(s.angular_acceleration); }, nb::rv_policy::automatic,
                     "alpha(t) = d omega/dt, world frame, shape (3,)")
        .def_ro("distance", &State::distance, "s = S(t), the distance along the path")
        .def_ro("path_parameter", &State::path_parameter, "u = U(s), the path spline's own parameter")
        .def_prop_ro("speed", &State::speed, "|v(t)|")
        .def("__repr__", [](const State& s) {
            return "State(time=" + number_text(s.time) + ", position=[" + number_text(s.position.x) + ", " +
                   number_text(s.position.y) + ", " + number_text(s.position.z) + "])";
        });

    nb::class_<Samples>(m, "Samples", "Sampled states: contiguous float64 arrays, one row per time.")
        .def_prop_ro("t", [](const Samples& s) { return s.t; }, nb::rv_policy::automatic, "times, shape (n,)")
        .def_prop_ro("position", [](const Samples& s) { return s.position; }, nb::rv_policy::automatic, "shape (n, 3)")
        .def_prop_ro("velocity", [](const Samples& s) { return s.velocity; }, nb::rv_policy::automatic, "shape (n, 3)")
        .def_prop_ro("acceleration", [](const Samples& s) { return s.acceleration; }, nb::rv_policy::automatic, "shape (n, 3)")
        .def_prop_ro("orientation", [](const Samples& s) { return s.orientation; }, nb::rv_policy::automatic, "shape (n, 4), (w, x, y, z), sign-continuous")
        .def_prop_ro("angular_velocity", [](const Samples& s) { return s.angular_velocity; }, nb::rv_policy::automatic, "shape (n, 3), world or body frame")
        .def_prop_ro("angular_acceleration", [](const Samples& s) { return s.angular_acceleration; }, nb::rv_policy::automatic, "shape (n, 3), world or body frame")
        .def_prop_ro("distance", [](const Samples& s) { return s.distance; }, nb::rv_policy::automatic, "shape (n,)")
        .def_prop_ro("path_parameter", [](const Samples& s) { return s.path_parameter; }, nb::rv_policy::automatic, "shape (n,)")
        .def_ro("body_frame", &Samples::body_frame, "angular quantities in the body frame")
        .def("__len__", &Samples::size)
        .def("to_csv", &write_csv, "path"_a, nb::kw_only(), "columns"_a = nb::none(), "precision"_a = 0,
             "Writes the rows as `scriptmotion eval --format csv` does (same bytes for the same times).");

    nb::class_<PyMotion>(m, "Motion", "An immutable, ready-to-sample motion.")
        .def_prop_ro("name", [](const PyMotion& p) { return p.motion.name(); })
        .def_prop_ro("start_time", [](const PyMotion& p) { return p.motion.start_time(); })
        .def_prop_ro("end_time", [](const PyMotion& p) { return p.motion.end_time(); })
        .def_prop_ro("path_length", [](const PyMotion& p) { return p.motion.path_length(); })
        .def_prop_ro(
            "length_unit", [](const PyMotion& p) { return std::string(length_unit_name(p.motion.length_unit())); },
            "the spec's units.length (m, cm, mm, in or ft): every length the module returns is in it")
        .def_ro("warnings", &PyMotion::warnings, "the load's warnings, as the CLI prints them")
        .def("summary", &summary, nb::kw_only(), "progress"_a = nb::none(),
             "What `scriptmotion info --json` prints, as a dict (the extremes found by sampling); progress: "
             "a callable told progress(done, total) now and then, and at the end.")
        .def("timing_report", &timing_report_dict,
             "timing.fastest: what binds, as `info --json`'s \"limits\" (scriptmotion(1) INFO); None for another timing")
        .def(
            "prepare", [](const PyMotion& p) { p.motion.prepare(); }, nb::call_guard<nb::gil_scoped_release>(),
            "Builds now, on every core, what sampling would build on first use (long paths).")
        .def(
            "at",
            [](const PyMotion& p, double t) {
                time_in_range(p.motion.time_range(), "the motion's", t, OutsideRange::error, "t");
                return p.motion.at(t);
            },
            "t"_a, "The state at t (q with w >= 0 is not guaranteed: sample() makes signs continuous).")
        .def(
            "breakpoints",
            [](const PyMotion& p, std::optional<double> t0, std::optional<double> t1) {
                const std::vector<double> b =
                    p.motion.breakpoints(t0.value_or(p.motion.start_time()), t1.value_or(p.motion.end_time()));
                return small_array(b.data(), b.size());
            },
            "t0"_a = nb::none(), "t1"_a = nb::none(),
            "The times in (t0, t1) where the state is not smooth (knots, piece joins), sorted.")
        .def(
            "sample",
            [](const PyMotion& p, nb::handle times, bool body_frame, const std::string& velocity,
               std::optional<double> step, nb::handle out) -> nb::object {
                if (!out.is_none()) return sample_into_samples(p.motion, times, body_frame, step_of(velocity, step, std::nullopt), out);
                const Times array = as_times(times);
                return nb::cast(sample(p.motion, array.data(), array.shape(0), body_frame,
                                       step_of(velocity, step, std::nullopt)));
            },
            "times"_a, nb::kw_only(), "body_frame"_a = false, "velocity"_a = "exact", "step"_a = nb::none(),
            "out"_a = nb::none(),
            "The states at `times` (sign-continuous q), as `eval --times` gives them; velocity='step' "
            "with step=H gives the step velocities over [t, t + H] (`eval --velocity step --step H`); "
            "out: a Samples of len(times) rows filled in place (and returned) instead of new arrays.")
        .def(
            "sample_dt",
            [](const PyMotion& p, double dt, std::optional<double> start, std::optional<double> end,
               bool body_frame, const std::string& velocity, std::optional<double> step) {
                return sample_dt(p.motion, dt, start, end, body_frame, velocity, step);
            },
            "dt"_a, nb::kw_only(), "start"_a = nb::none(), "end"_a = nb::none(), "body_frame"_a = false,
            "velocity"_a = "exact", "step"_a = nb::none(),
            "The times of `eval --dt DT` (start/end: --from/--to); velocity='step' steps by dt unless step is given.")
        .def(
            "sample_count",
            [](const PyMotion& p, long long n, std::optional<double> start, std::optional<double> end,
               bool body_frame, const std::string& velocity, std::optional<double> step) {
                return sample_count(p.motion, n, start, end, body_frame, velocity, step);
            },
            "n"_a, nb::kw_only(), "start"_a = nb::none(), "end"_a = nb::none(), "body_frame"_a = false,
            "velocity"_a = "exact", "step"_a = nb::none(), "The times of `eval --samples N`.")
        .def(
            "write_gltf",
            [](const PyMotion& p, const std::string& path, std::optional<double> dt, std::optional<double> tolerance,
               std::optional<double> start, std::optional<double> end, std::optional<bool> binary,
               const std::string& interpolation, bool mesh, std::optional<double> mesh_size, bool path_line,
               const std::string& up, std::size_t max_keys) {
                return write_gltf_file(p.motion, path, dt, tolerance, start, end, binary, interpolation, mesh,
                                       mesh_size, path_line, up, max_keys);
            },
            "path"_a, "dt"_a = nb::none(), "tolerance"_a = nb::none(), nb::kw_only(), "start"_a = nb::none(),
            "end"_a = nb::none(), "binary"_a = nb::none(), "interpolation"_a = "cubic", "mesh"_a = true,
            "mesh_size"_a = nb::none(), "path_line"_a = false, "up"_a = "y", "max_keys"_a = kMaxGltfKeys,
            "Writes a glTF 2.0 asset as `eval --format gltf` (or glb: binary, or a path ending in .glb) does, "
            "keys every dt or chosen for a tolerance; returns what --verbose reports.")
        .def(
            "write_usd",
            [](const PyMotion& p, const std::string& path, std::optional<double> dt, std::optional<double> tolerance,
               std::optional<double> rate, std::optional<long long> samples, std::optional<double> start,
               std::optional<double> end, const std::string& velocity, std::optional<double> step, const std::string& up,
               bool mesh, std::optional<double> mesh_size, std::optional<std::string> length_unit, std::size_t max_keys,
               nb::handle progress) {
                const UsdArguments a{dt, rate, samples, tolerance, start, end, velocity, step, up, mesh, mesh_size,
                                     length_unit, max_keys};
                write_usd_file(single_body_scene(p.motion), path, a, std::nullopt, SceneFrame::world, progress);
            },
            "path"_a, "dt"_a = nb::none(), "tolerance"_a = nb::none(), nb::kw_only(), "rate"_a = nb::none(),
            "samples"_a = nb::none(), "start"_a = nb::none(), "end"_a = nb::none(), "velocity"_a = "exact",
            "step"_a = nb::none(), "up"_a = "y", "mesh"_a = true, "mesh_size"_a = nb::none(),
            "length_unit"_a = nb::none(), "max_keys"_a = kMaxUsdKeys, "progress"_a = nb::none(),
            "Writes a USD stage (.usda) as `eval --format usda` does with the same options, the same bytes: keys "
            "every dt (or at rate Hz), n=samples evenly, or chosen for a tolerance (scriptmotion(1) USD); "
            "progress: a callable told progress(done, total) now and then, and at the end.");

    nb::class_<PyScene>(m, "Scene",
                        "An immutable scene: several bodies, bodies carried by bodies (parent) and bodies "
                        "aimed at points or bodies (rotation.look_at), each with its exact composed state.")
        .def_prop_ro("name", [](const PyScene& p) { return p.scene.name(); })
        .def_prop_ro("start_time", [](const PyScene& p) { return p.scene.start_time(); },
                     "the latest of the bodies' start times: the scene's range is the intersection of theirs")
        .def_prop_ro("end_time", [](const PyScene& p) { return p.scene.end_time(); },
                     "the earliest of the bodies' end times")
        .def_prop_ro(
            "length_unit", [](const PyScene& p) { return std::string(length_unit_name(p.scene.length_unit())); },
            "the spec's units.length: every length the scene returns is in it")
        .def_prop_ro(
            "bodies",
            [](const PyScene& p) {
                std::vector<std::string> names;
                for (const SceneBody& body : p.scene.bodies()) names.push_back(body.name);
                return names;
            },
            "the bodies' names, in the file's order")
        .def_ro("warnings", &PyScene::warnings, "the load's warnings (every body's), as the CLI prints them")
        .def(
            "parent",
            [](const PyScene& p, const std::string& name) -> std::optional<std::string> {
                const SceneBody& body = p.scene.body(body_index(p.scene, name));
                if (!body.parent) return std::nullopt;
                return p.scene.body(*body.parent).name;
            },
            "name"_a, "The name of the body that carries body `name`, or None (the world).")
        .def(
            "motion",
            [](const PyScene& p, const std::string& name) {
                const std::size_t i = body_index(p.scene, name);
                PyMotion m{p.scene.body(i).motion, {}, p.sources[i], p.origin};
                m.origin.body = name;
                for (const Diagnostic& d : m.motion.warnings()) m.warnings.push_back(d.format());
                return m;
            },
            "name"_a,
            "Body `name`'s own motion: in its parent's frame (the world's for a body without one), over its own "
            "time range. For a look_at body its rotation is the identity: the scene aims it (use sample()).")
        .def(
            "prepare", [](const PyScene& p) { p.scene.prepare(); }, nb::call_guard<nb::gil_scoped_release>(),
            "Builds now what sampling would build on first use, for every body.")
        .def(
            "at", [](const PyScene& p, double t, const std::string& frame) { return scene_at(p.scene, t, frame_of(frame)); },
            "t"_a, nb::kw_only(), "frame"_a = "world",
            "Every body's state at t, {name: State} in the file's order; frame='parent': each in its parent's "
            "frame. q with w >= 0 is not guaranteed: sample() makes signs continuous.")
        .def(
            "breakpoints",
            [](const PyScene& p, const std::string& name, std::optional<double> t0, std::optional<double> t1) {
                const std::vector<double> b = p.scene.breakpoints(
                    body_index(p.scene, name), t0.value_or(p.scene.start_time()), t1.value_or(p.scene.end_time()));
                return small_array(b.data(), b.size());
            },
            "name"_a, "t0"_a = nb::none(), "t1"_a = nb::none(),
            "The times in (t0, t1) where body `name`'s world state is not smooth: its own and those of the "
            "bodies it depends on (parents, look_at target), sorted.")
        .def(
            "sample",
            [](const PyScene& p, nb::handle times, std::optional<std::string> body, const std::string& frame,
               bool body_frame, const std::string& velocity, std::optional<double> step) {
                const Times array = as_times(times);
                return sample_scene(p.scene, chosen_body(p.scene, body), frame_of(frame), array.data(),
                                    array.shape(0), body_frame, step_of(velocity, step, std::nullopt));
            },
            "times"_a, nb::kw_only(), "body"_a = nb::none(), "frame"_a = "world", "body_frame"_a = false,
            "velocity"_a = "exact", "step"_a = nb::none(),
            "Body `body`'s states at `times` (sign-continuous q), as `eval SCENE --body NAME --times` gives "
            "them; frame='parent' (--frame parent): in its parent's frame; body may be left out in a scene of "
            "one body.")
        .def(
            "sample_dt",
            [](const PyScene& p, double dt, std::optional<std::string> body, std::optional<double> start,
               std::optional<double> end, const std::string& frame, bool body_frame, const std::string& velocity,
               std::optional<double> step) {
                const std::size_t i = chosen_body(p.scene, body);
                const SceneFrame f = frame_of(frame);
                const SampleTimes times = every_dt(scene_window(p.scene, start, end), dt);
                return sample_scene_times(p.scene, i, f, times, body_frame, step_of(velocity, step, dt));
            },
            "dt"_a, nb::kw_only(), "body"_a = nb::none(), "start"_a = nb::none(), "end"_a = nb::none(),
            "frame"_a = "world", "body_frame"_a = false, "velocity"_a = "exact", "step"_a = nb::none(),
            "The times of `eval SCENE --body NAME --dt DT` (start/end: --from/--to).")
        .def(
            "sample_count",
            [](const PyScene& p, long long n, std::optional<std::string> body, std::optional<double> start,
               std::optional<double> end, const std::string& frame, bool body_frame, const std::string& velocity,
               std::optional<double> step) {
                const std::size_t i = chosen_body(p.scene, body);
                const SceneFrame f = frame_of(frame);
                const std::size_t count = sample_count_of(n);
                const TimeWindow w = scene_window(p.scene, start, end);
                return sample_scene_times(p.scene, i, f, SampleTimes::evenly(w.t0, w.t1, count), body_frame,
                                          step_of(velocity, step, std::nullopt));
            },
            "n"_a, nb::kw_only(), "body"_a = nb::none(), "start"_a = nb::none(), "end"_a = nb::none(),
            "frame"_a = "world", "body_frame"_a = false, "velocity"_a = "exact", "step"_a = nb::none(),
            "The times of `eval SCENE --body NAME --samples N`.")
        .def(
            "write_usd",
            [](const PyScene& p, const std::string& path, std::optional<double> dt, std::optional<double> tolerance,
               std::optional<double> rate, std::optional<long long> samples, std::optional<double> start,
               std::optional<double> end, const std::string& velocity, std::optional<double> step, const std::string& up,
               bool mesh, std::optional<double> mesh_size, std::optional<std::string> length_unit, std::size_t max_keys,
               std::optional<std::string> body, const std::string& frame, nb::handle progress) {
                const UsdArguments a{dt, rate, samples, tolerance, start, end, velocity, step, up, mesh, mesh_size,
                                     length_unit, max_keys};
                const std::optional<std::size_t> only = body ? std::optional(body_index(p.scene, *body)) : std::nullopt;
                write_usd_file(p.scene, path, a, only, frame_of(frame), progress);
            },
            "path"_a, "dt"_a = nb::none(), "tolerance"_a = nb::none(), nb::kw_only(), "rate"_a = nb::none(),
            "samples"_a = nb::none(), "start"_a = nb::none(), "end"_a = nb::none(), "velocity"_a = "exact",
            "step"_a = nb::none(), "up"_a = "y", "mesh"_a = true, "mesh_size"_a = nb::none(),
            "length_unit"_a = nb::none(), "max_keys"_a = kMaxUsdKeys, "body"_a = nb::none(), "frame"_a = "world",
            "progress"_a = nb::none(),
            "Writes the scene's USD stage as `eval SCENE --format usda` does with the same options (body: --body, "
            "frame: --frame), the same bytes; as Motion.write_usd otherwise.")
        .def("__repr__", [](const PyScene& p) {
            return "Scene(name=" + quote_text(p.scene.name()) + ", bodies=[" + body_names(p.scene) + "])";
        });

    m.def(
        "_time_states",
        [](const PyMotion& p, nb::handle times) {
            const Times array = as_times(times);
            return time_states(p.motion, array.data(), array.shape(0));
        },
        "motion"_a, "times"_a, "For scripts/bench-python: seconds for these states in C++ alone (fresh, warm).");
    m.def(
        "_loads_scene",
        [](nb::bytes text, const std::string& name, const std::vector<std::string>& overrides) {
            PyScene s = make_scene(parse_scene(std::string(text.c_str(), text.size()), name, parse_overrides(overrides, name)));
            s.origin = {std::string(text.c_str(), text.size()), name, overrides, std::nullopt};
            return s;
        },
        "text"_a, "name"_a, "overrides"_a = std::vector<std::string>());
    m.def(
        "_loads",
        [](nb::bytes text, const std::string& name, const std::vector<std::string>& overrides) {
            PyMotion m = make_motion(parse_spec(std::string(text.c_str(), text.size()), name, parse_overrides(overrides, name)));
            m.origin = {std::string(text.c_str(), text.size()), name, overrides, std::nullopt};
            return m;
        },
        "text"_a, "name"_a, "overrides"_a = std::vector<std::string>());
    bind_distribution(m);
}
