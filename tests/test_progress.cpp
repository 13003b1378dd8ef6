// Progress (base/progress.hpp) told by the long calls: the sampling run, the glTF and USD
// planners and the summary. Each is told in order, its last report the whole, and what it
// computes is the same with an observer and without one.

#include "test_support.hpp"

#include <scriptmotion/base/progress.hpp>
#include <scriptmotion/output/gltf_scene.hpp>
#include <scriptmotion/output/usd.hpp>
#include <scriptmotion/scene/scene.hpp>
#include <scriptmotion/scene/scene_run.hpp>
#include <scriptmotion/spec/spec.hpp>
#include <scriptmotion/summary/summary.hpp>

#include <doctest/doctest.h>

#include <filesystem>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

using namespace scriptmotion;

namespace {

// Every report, in order.
struct Recorded final : Progress {
    std::vector<std::pair<double, double>> calls;
    void advance(double done, double total) override { calls.emplace_back(done, total); }
};

// Reports in order, done never decreasing, within [0, total], total the same, the last the whole.
void check_told(const Recorded& r) {
    REQUIRE(!r.calls.empty());
    for (std::size_t i = 0; i < r.calls.size(); ++i) {
        CHECK(r.calls[i].second > 0);
        CHECK(r.calls[i].first >= 0);
        CHECK(r.calls[i].first <= r.calls[i].second);
        if (i > 0) {
            CHECK(r.calls[i].first >= r.calls[i - 1].first);
            CHECK(r.calls[i].second == r.calls[i - 1].second);
        }
    }
    CHECK(r.calls.back().first == r.calls.back().second);
}

Scene scene_file(const std::string& relative) {
    return build_scene(load_scene((std::filesystem::path(SCRIPTMOTION_SOURCE_DIR) / relative).string()));
}

// The rows a run writes, as text.
struct Rows final : SampleSink {
    std::ostringstream out;
    void write(const State& s, std::size_t body) override {
        out << body << ' ' << s.time << ' ' << s.position.x << ' ' << s.orientation.w << '\n';
    }
};

std::string usda(const UsdStage& stage) {
    std::ostringstream out;
    write_usda(out, stage);
    return out.str();
}

}  // namespace

TEST_CASE("progress: a scene's sampling run and a lone motion's are told the times done") {
    for (const char* spec : {"specs/scenes/02_turntable_slider.yaml", "specs/examples/06_feeder_tray_loop.yaml"}) {
        CAPTURE(spec);
        const Scene scene = scene_file(spec);
        const SampleTimes times = SampleTimes::evenly(scene.start_time(), scene.end_time(), 1000);
        Rows told, untold;
        Recorded r;
        SceneRun(scene, SceneFrame::world, std::nullopt, std::nullopt).run(times, told, &r);
        SceneRun(scene, SceneFrame::world, std::nullopt, std::nullopt).run(times, untold);
        check_told(r);
        CHECK(r.calls.back().second == 1000);
        CHECK(r.calls.size() >= 8);  // every block, not only the end
        CHECK(told.out.str() == untold.out.str());
    }
}

TEST_CASE("progress: the USD stage at times and within a tolerance, the glTF planner") {
    const Scene scene = scene_file("specs/scenes/02_turntable_slider.yaml");
    const double t0 = scene.start_time(), t1 = scene.end_time();
    UsdOptions options;
    Recorded at, within, gltf;
    CHECK(usda(usd_stage_at(scene, SampleTimes::evenly(t0, t1, 500), options, &at)) ==
          usda(usd_stage_at(scene, SampleTimes::evenly(t0, t1, 500), options)));
    check_told(at);
    CHECK(usda(usd_stage_within(scene, t0, t1, 1e-4, kMaxUsdKeys, options, &within)) ==
          usda(usd_stage_within(scene, t0, t1, 1e-4, kMaxUsdKeys, options)));
    check_told(within);
    CHECK(within.calls.back().second == 2);  // the planning, then the prims
    const GltfSceneKeys keys = gltf_scene_keys_within(scene, t0, t1, 1e-4, GltfInterpolation::cubic, kMaxGltfKeys, {}, &gltf);
    check_told(gltf);
    CHECK(keys.nodes.size() == scene.size());
}

TEST_CASE("progress: a lone motion's glTF keys are told the time planned; info's summary the samples") {
    const Scene lone = scene_file("specs/examples/10_follow_path_helix.yaml");
    Recorded planned, summarised, body;
    const GltfSceneKeys keys = gltf_scene_keys_within(lone, lone.start_time(), lone.end_time(), 1e-6,
                                                      GltfInterpolation::cubic, kMaxGltfKeys, {}, &planned);
    check_told(planned);
    CHECK(planned.calls.size() == keys.nodes.front().keys.keys.size() - 1);  // every key after the first
    const MotionSummary with = summarize(lone.body(0).motion, &summarised);
    check_told(summarised);
    CHECK(with.max_speed.value == summarize(lone.body(0).motion).max_speed.value);
    const Scene scene = scene_file("specs/scenes/03_camera_dolly.yaml");
    for (std::size_t i = 0; i < scene.size(); ++i) {
        Recorded r;
        CHECK(summarize(scene, i, &r).max_acceleration.time == summarize(scene, i).max_acceleration.time);
        check_told(r);
    }
}

TEST_CASE("progress: a part of a larger work is told to the whole as its share") {
    Recorded whole;
    ProgressPart first(&whole, 0, 4), third(&whole, 2, 4);
    first.advance(5, 10);
    third.advance(10, 10);
    REQUIRE(whole.calls.size() == 2);
    CHECK(whole.calls[0] == std::pair(0.5, 4.0));
    CHECK(whole.calls[1] == std::pair(3.0, 4.0));
    CHECK(first.get() == &first);
    ProgressPart none(nullptr, 0, 2);
    CHECK(none.get() == nullptr);
    none.advance(1, 2);  // told to nothing
}
