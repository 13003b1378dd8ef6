// state_columns.hpp: states written into caller-owned columns, one motion or many on several
// threads, checked against Sampler's states row by row, bit for bit.

#include "test_support.hpp"

#include <scriptmotion/sampling/sampling.hpp>
#include <scriptmotion/sampling/state_columns.hpp>

#include <doctest/doctest.h>

#include <cstring>
#include <vector>

using namespace scriptmotion;
using namespace scriptmotion::test;

namespace {

struct OwnedColumns {
    explicit OwnedColumns(std::size_t rows)
        : t(rows), p(3 * rows), v(3 * rows), a(3 * rows), q(4 * rows), w(3 * rows), alpha(3 * rows), s(rows), u(rows) {}
    StateColumns columns() {
        return {t.data(), p.data(), v.data(), a.data(), q.data(), w.data(), alpha.data(), s.data(), u.data()};
    }
    std::vector<double> t, p, v, a, q, w, alpha, s, u;
};

Motion variant(double duration) {
    return motion_from_yaml(R"(scriptmotion: 1
path:
  bspline:
    points: [[0, 0, 0], [1, 2, 0], [3, 3, 1], [4, 1, 2], [6, 0, 2]]
timing:
  ease_in_out: {duration: )" + std::to_string(duration) + R"(}
rotation:
  follow_path: {}
)");
}

bool same(double x, double y) { return std::memcmp(&x, &y, sizeof x) == 0; }

}  // namespace

TEST_CASE("state columns: sample_many_into equals Sampler on each motion alone, on any number of threads") {
    std::vector<Motion> motions;
    for (int k = 0; k < 7; ++k) motions.push_back(variant(4 + 0.25 * k));
    std::vector<const Motion*> pointers;
    for (const Motion& m : motions) pointers.push_back(&m);
    std::vector<double> times;
    for (int k = 0; k <= 300; ++k) times.push_back(4.0 * k / 300);
    for (const std::optional<double> step : {std::optional<double>(), std::optional<double>(1e-3)}) {
        for (const bool body_frame : {false, true}) {
            for (const unsigned threads : {1u, 3u, 0u}) {
                OwnedColumns out(motions.size() * times.size());
                sample_many_into(pointers, times, step, body_frame, out.columns(), threads);
                for (std::size_t m = 0; m < motions.size(); ++m) {
                    Sampler sampler(motions[m], step);
                    for (std::size_t k = 0; k < times.size(); ++k) {
                        const State s = sampler.next(times[k]);
                        const std::size_t row = m * times.size() + k;
                        const BodyFrameRates rates = body_frame ? body_frame_rates(s)
                                                                : BodyFrameRates{s.angular_velocity, s.angular_acceleration};
                        REQUIRE(same(out.t[row], s.time));
                        REQUIRE(same(out.p[3 * row + 1], s.position.y));
                        REQUIRE(same(out.v[3 * row + 2], s.velocity.z));
                        REQUIRE(same(out.a[3 * row], s.acceleration.x));
                        REQUIRE(same(out.q[4 * row], s.orientation.w));
                        REQUIRE(same(out.q[4 * row + 3], s.orientation.z));
                        REQUIRE(same(out.w[3 * row + 2], rates.angular_velocity.z));
                        REQUIRE(same(out.alpha[3 * row + 1], rates.angular_acceleration.y));
                        REQUIRE(same(out.s[row], s.distance));
                        REQUIRE(same(out.u[row], s.path_parameter));
                    }
                }
            }
        }
    }
}

TEST_CASE("state columns: a time outside any motion's range is refused before anything is written") {
    const Motion shorter = variant(2), longer = variant(4);
    const std::vector<const Motion*> motions{&longer, &shorter};
    const std::vector<double> times{0, 1, 3};
    OwnedColumns out(motions.size() * times.size());
    std::fill(out.t.begin(), out.t.end(), -1.0);
    CHECK_THROWS_AS(sample_many_into(motions, times, std::nullopt, false, out.columns()), ArgumentError);
    for (const double t : out.t) CHECK(t == -1.0);
    CHECK_THROWS_WITH_AS(sample_into(shorter, times, std::nullopt, false, out.columns()),
                         doctest::Contains("times[2]"), ArgumentError);
}
