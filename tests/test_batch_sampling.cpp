// The batch call Motion::sample and the loops built on it (Timing::at_each, Sampler::run)
// give the bits of at(), one time at a time, on every example and on paths with stops,
// whatever the order of the times.

#include "test_support.hpp"

#include <scriptmotion/sampling/sampling.hpp>

#include <doctest/doctest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <random>
#include <stdexcept>
#include <vector>

using namespace scriptmotion;
using namespace scriptmotion::test;

namespace {

struct NamedMotion {
    std::string name;
    Motion motion;
};

// Every example, and paths of other degrees, with a stop of the parameterisation, with a near
// cusp, and a closed one with follow_path.
std::vector<NamedMotion> motions() {
    std::vector<NamedMotion> all;
    std::vector<std::filesystem::path> files;
    for (const auto& entry : std::filesystem::directory_iterator(std::filesystem::path(SCRIPTMOTION_SOURCE_DIR) / "specs" / "examples")) {
        if (entry.path().extension() == ".yaml") files.push_back(entry.path());
    }
    std::sort(files.begin(), files.end());
    REQUIRE(files.size() >= 12);
    for (const auto& file : files) all.push_back({file.filename().string(), build_motion(load_spec(file.string()))});
    const std::pair<const char*, const char*> extra[] = {
        {"stop", R"(scriptmotion: 1
path: {bspline: {points: [[0, 0, 0], [2, 0, 0], [0, 0, 0], [2, 0, 0]]}}
timing: {constant_speed: {duration: 2}}
)"},
        {"near cusp", R"(scriptmotion: 1
path: {bspline: {points: [[0, 0, 0], [3, 0, 0], [0, 0.02, 0], [3, 0.04, 0]]}}
timing: {ease_in_out: {duration: 1}}
)"},
        {"degree 2", R"(scriptmotion: 1
path: {bspline: {degree: 2, points: [[0, 0, 0], [1, 2, 0], [3, 1, 1], [4, 3, 0], [6, 0, 2]]}}
timing: {ease_in_out: {duration: 3}}
)"},
        {"degree 5, follow_path", R"(scriptmotion: 1
path: {bspline: {degree: 5, points: [[0, 0, 0], [1, 2, 0], [3, 1, 1], [4, 3, 0], [6, 0, 2], [7, 1, 1], [8, 2, 0]]}}
timing: {constant_speed: {duration: 4}}
rotation: {follow_path: {forward: [1, 0, 0], up: [0, 0, 1]}}
)"},
        {"degree 4", R"(scriptmotion: 1
path: {bspline: {degree: 4, points: [[0, 0, 0], [1, 2, 0], [3, 1, 1], [4, 3, 0], [6, 0, 2], [7, 1, 1]]}}
timing: {ease_in_out: {duration: 2}}
)"},
    };
    for (const auto& [name, yaml] : extra) all.push_back({name, motion_from_yaml(yaml)});
    return all;
}

// Times of every kind: evenly over the range with its ends, each breakpoint and its two
// neighbouring doubles, outside the range (clamped), and random ones.
std::vector<double> sorted_times(const Motion& motion) {
    const double t0 = motion.start_time(), t1 = motion.end_time(), d = t1 - t0;
    std::vector<double> times;
    for (int k = 0; k <= 2000; ++k) times.push_back(k == 2000 ? t1 : t0 + d * k / 2000);
    for (double b : motion.breakpoints(t0, t1)) {
        times.insert(times.end(), {std::nextafter(b, t0), b, std::nextafter(b, t1)});
    }
    times.insert(times.end(), {t0 - 1, std::nextafter(t0, t1), std::nextafter(t1, t0), t1 + 1});
    std::mt19937_64 random(7);
    std::uniform_real_distribution<double> uniform(t0 - 0.1 * d, t1 + 0.1 * d);
    for (int k = 0; k < 500; ++k) times.push_back(uniform(random));
    std::sort(times.begin(), times.end());
    return times;
}

bool same_bits(const State& a, const State& b) { return std::memcmp(&a, &b, sizeof(State)) == 0; }

bool finite(const State& s) {
    const double values[] = {s.time, s.position.x, s.position.y, s.position.z, s.velocity.x, s.velocity.y, s.velocity.z,
                             s.acceleration.x, s.acceleration.y, s.acceleration.z, s.orientation.w, s.orientation.x,
                             s.orientation.y, s.orientation.z, s.angular_velocity.x, s.angular_velocity.y,
                             s.angular_velocity.z, s.angular_acceleration.x, s.angular_acceleration.y,
                             s.angular_acceleration.z, s.distance, s.path_parameter};
    return std::all_of(std::begin(values), std::end(values), [](double v) { return std::isfinite(v); });
}

// The times in increasing order, shuffled and decreasing.
std::vector<std::vector<double>> orders(const Motion& motion) {
    std::vector<double> sorted = sorted_times(motion), shuffled = sorted, decreasing = sorted;
    std::shuffle(shuffled.begin(), shuffled.end(), std::mt19937_64(11));
    std::reverse(decreasing.begin(), decreasing.end());
    return {sorted, shuffled, decreasing};
}

class Collect : public SampleSink {
public:
    void write(const State& state, std::size_t) override { states.push_back(state); }
    std::vector<State> states;
};

}  // namespace

// (State is 22 doubles without padding, so memcmp compares exactly its values' bits.)
static_assert(sizeof(State) == 22 * sizeof(double));

TEST_CASE("batch sampling: sample() gives at()'s bits for every time, in any order") {
    for (const auto& [name, motion] : motions()) {
        CAPTURE(name);
        for (const std::vector<double>& times : orders(motion)) {
            std::vector<State> batch(times.size());
            motion.sample(times, batch);
            std::size_t differ = 0, not_finite = 0;
            for (std::size_t k = 0; k < times.size(); ++k) {
                differ += !same_bits(batch[k], motion.at(times[k]));
                not_finite += !finite(batch[k]);
            }
            CHECK(differ == 0);
            CHECK(not_finite == 0);
            // Warm-started: the same states as at(t, hint) in turn, and the hint left the same.
            SampleHint batch_hint, single_hint;
            std::vector<State> halves(times.size());
            const std::size_t half = times.size() / 2;
            motion.sample(std::span(times).first(half), std::span(halves).first(half), batch_hint);
            motion.sample(std::span(times).subspan(half), std::span(halves).subspan(half), batch_hint);
            differ = 0;
            for (std::size_t k = 0; k < times.size(); ++k) differ += !same_bits(halves[k], motion.at(times[k], single_hint));
            CHECK(differ == 0);
            CHECK(batch_hint.timing.piece == single_hint.timing.piece);
            CHECK(std::memcmp(&batch_hint.timing.x, &single_hint.timing.x, sizeof(double)) == 0);
            CHECK(batch_hint.arc_length.segment == single_hint.arc_length.segment);
        }
    }
}

TEST_CASE("batch sampling: Timing::at_each gives at()'s bits, the limit from the left at the end") {
    for (const auto& [name, motion] : motions()) {
        CAPTURE(name);
        const Timing& timing = motion.timing();
        for (const std::vector<double>& times : orders(motion)) {
            std::vector<TimingJet> batch(times.size());
            TimingHint batch_hint, single_hint;
            timing.at_each(times, batch, batch_hint);
            std::size_t differ = 0;
            for (std::size_t k = 0; k < times.size(); ++k) {
                const TimingJet single = timing.at(times[k], single_hint, times[k] >= timing.end());
                differ += std::memcmp(&batch[k], &single, sizeof(TimingJet)) != 0;
            }
            CHECK(differ == 0);
            CHECK(batch_hint.piece == single_hint.piece);
        }
    }
}

TEST_CASE("batch sampling: Sampler::run hands on the states of next(), signs continued") {
    for (const auto& [name, motion] : motions()) {
        CAPTURE(name);
        for (const std::vector<double>& times : orders(motion)) {
            Collect sink;
            Sampler(motion).run(SampleTimes::listed(times), sink);
            REQUIRE(sink.states.size() == times.size());
            Sampler one_by_one(motion);
            std::size_t differ = 0;
            for (std::size_t k = 0; k < times.size(); ++k) differ += !same_bits(sink.states[k], one_by_one.next(times[k]));
            CHECK(differ == 0);
        }
        // Fewer times than a block, and none.
        Collect few, none;
        Sampler(motion).run(SampleTimes::evenly(motion.start_time(), motion.end_time(), 3), few);
        Sampler(motion).run(SampleTimes::listed({}), none);
        CHECK(few.states.size() == 3);
        CHECK(none.states.empty());
    }
}

TEST_CASE("batch sampling: sample() refuses spans of different sizes and takes empty ones") {
    const Motion motion = motion_from_yaml(kConstantSpeedSpec);
    std::vector<double> times{0, 0.5, 1};
    std::vector<State> out(2);
    CHECK_THROWS_AS(motion.sample(times, out), std::invalid_argument);
    out.assign(4, State{});
    CHECK_THROWS_AS(motion.sample(times, out), std::invalid_argument);
    CHECK_NOTHROW(motion.sample(std::span<const double>{}, std::span<State>{}));
}
