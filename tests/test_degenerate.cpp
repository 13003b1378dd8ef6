// The article's degenerate cases: near cusps, stops of the parameterisation, multiple knots,
// coincident and collinear control points. Evaluation stays finite and exact; validate warns.

#include "curve/arclength_layout.hpp"
#include "test_support.hpp"

#include <doctest/doctest.h>

#include <chrono>

using namespace scriptmotion;
using namespace scriptmotion::test;

namespace {

bool finite(const Vec3& v) { return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z); }

std::string warnings_of(const Motion& motion) {
    std::string all;
    for (const auto& w : motion.warnings()) all += w.format() + "\n";
    return all;
}

}  // namespace

TEST_CASE("degenerate: a near cusp builds quickly, warns, and inverts exactly") {
    // |C'| dips to about 1% of its mean in the middle: once, this split panels until memory ran out.
    const auto start = std::chrono::steady_clock::now();
    const Motion motion = motion_from_yaml(R"(scriptmotion: 1
path: {bspline: {points: [[0, 0, 0], [3, 0, 0], [0, 0.02, 0], [3, 0.04, 0]]}}
timing: {constant_speed: {duration: 1}}
)");
    const ArcLengthCounts counts = arc_length_counts(motion.arc_length());  // builds every fit
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    MESSAGE("near cusp: " << counts.panels << " panels, " << counts.segments
                          << " segments of U (" << counts.newton_segments << " with Newton), built in "
                          << seconds << " s");
    CHECK(counts.panels <= 4096);
    CHECK(warnings_of(motion).find("near cusp") != std::string::npos);
    const ReferenceArcLength reference(motion.arc_length().path());
    double worst = 0;
    ArcLengthHint hint;
    for (int i = 0; i <= 2000; ++i) {
        const double s = motion.path_length() * i / 2000;
        const auto where = motion.arc_length().locate(s, hint);
        worst = std::max(worst, static_cast<double>(std::fabs(reference(where.piece, where.x) - s)) / motion.path_length());
        const State state = motion.at(i / 2000.0);
        CHECK(finite(state.velocity));
        CHECK(finite(state.acceleration));
    }
    MESSAGE("near cusp: max |S(U(s)) - s| / L = " << worst);
    CHECK(worst <= 1e-13);
}

TEST_CASE("degenerate: at a stop of the parameterisation (C' = C'' = 0) the state is finite and continuous") {
    // C'(x) = 6 (1 - 2x)^2 (1, 0, 0): zero with C'' at x = 1/2, the tangent the limit from C'''.
    const Motion motion = motion_from_yaml(R"(scriptmotion: 1
path: {bspline: {points: [[0, 0, 0], [2, 0, 0], [0, 0, 0], [2, 0, 0]]}}
timing: {constant_speed: {duration: 2}}
)");
    CHECK(motion.path_length() == doctest::Approx(2).epsilon(1e-14));
    // The stop is at s = 1 (x = 1/2): t = 1.
    for (double dt : {0.0, 1e-12, -1e-12, 1e-6, -1e-6, 1e-3, -1e-3}) {
        const State state = motion.at(1 + dt);
        INFO("t = 1 + " << dt);
        CHECK(finite(state.position));
        CHECK(finite(state.velocity));
        CHECK(finite(state.acceleration));
        CHECK(state.velocity.x == doctest::Approx(1).epsilon(1e-9));  // the body keeps its speed L / D
        CHECK(std::abs(state.velocity.y) + std::abs(state.velocity.z) == 0);
        CHECK(std::abs(state.position.x - (1 + dt)) <= 1e-12);
    }
}

TEST_CASE("degenerate: validate reports multiple knots, coincident and collinear points with positions") {
    const CommandResult r = run_cli("validate -", R"(scriptmotion: 1
path:
  bspline:
    points: [[0, 0, 0], [1, 1, 0], [1, 1, 0], [2, 3, 1], [4, 2, 0], [5, 2, 0], [6, 2, 0], [7, 4, 1]]
    knots: [0, 0, 0, 0, 1, 2, 2, 3, 4, 4, 4, 4]
timing: {constant_speed: {duration: 1}}
)");
    CHECK(r.status == 0);
    INFO(r.err);
    CHECK(r.err.find("<stdin>:5:") != std::string::npos);  // the knots line
    CHECK(r.err.find("multiplicity") != std::string::npos);
    CHECK(r.err.find("coincide") != std::string::npos);
    CHECK(r.err.find("collinear") != std::string::npos);
}
