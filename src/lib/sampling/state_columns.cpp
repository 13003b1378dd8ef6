#include <scriptmotion/sampling/state_columns.hpp>

#include <scriptmotion/sampling/sampling.hpp>

#include <algorithm>
#include <atomic>
#include <exception>
#include <string>
#include <thread>
#include <vector>

namespace scriptmotion {
namespace {

void put(double* out, const Vec3& v) { out[0] = v.x, out[1] = v.y, out[2] = v.z; }

// Rows first..first+n of columns, as columns of their own.
StateColumns rows_from(const StateColumns& c, std::size_t first) {
    return {c.t + first,
            c.position + 3 * first,
            c.velocity + 3 * first,
            c.acceleration + 3 * first,
            c.orientation + 4 * first,
            c.angular_velocity + 3 * first,
            c.angular_acceleration + 3 * first,
            c.distance + first,
            c.path_parameter + first};
}

void check_times(const Motion& motion, std::span<const double> times) {
    for (std::size_t k = 0; k < times.size(); ++k) {
        if (!(times[k] >= motion.start_time() && times[k] <= motion.end_time())) {
            time_in_range(motion.time_range(), "the motion's", times[k], OutsideRange::error, "times[" + std::to_string(k) + "]");  // throws, saying why
        }
    }
}

// sample_into without the check.
void sample_checked(const Motion& motion, std::span<const double> times, std::optional<double> step, bool body_frame,
                    const StateColumns& out) {
    Sampler sampler(motion, step);
    constexpr std::size_t kBlock = 128;  // the batch call a block at a time, then the columns
    State block[kBlock];
    for (std::size_t first = 0; first < times.size(); first += kBlock) {
        const std::size_t count = std::min(kBlock, times.size() - first);
        sampler.sample(times.subspan(first, count), {block, count});
        for (std::size_t i = 0; i < count; ++i) put_state_row(out, first + i, block[i], body_frame);
    }
}

}  // namespace

void put_state_row(const StateColumns& out, std::size_t k, const State& state, bool body_frame) {
    const BodyFrameRates rates =
        body_frame ? body_frame_rates(state) : BodyFrameRates{state.angular_velocity, state.angular_acceleration};
    out.t[k] = state.time;
    put(out.position + 3 * k, state.position);
    put(out.velocity + 3 * k, state.velocity);
    put(out.acceleration + 3 * k, state.acceleration);
    double* q = out.orientation + 4 * k;
    q[0] = state.orientation.w, q[1] = state.orientation.x, q[2] = state.orientation.y, q[3] = state.orientation.z;
    put(out.angular_velocity + 3 * k, rates.angular_velocity);
    put(out.angular_acceleration + 3 * k, rates.angular_acceleration);
    out.distance[k] = state.distance;
    out.path_parameter[k] = state.path_parameter;
}

void sample_into(const Motion& motion, std::span<const double> times, std::optional<double> step, bool body_frame,
                 const StateColumns& out) {
    check_times(motion, times);
    sample_checked(motion, times, step, body_frame, out);
}

void sample_many_into(std::span<const Motion* const> motions, std::span<const double> times,
                      std::optional<double> step, bool body_frame, const StateColumns& out, unsigned threads) {
    for (const Motion* motion : motions) check_times(*motion, times);
    const std::size_t wanted = threads ? threads : std::max(1u, std::thread::hardware_concurrency());
    const std::size_t count = std::min(wanted, motions.size());
    // Motions are taken one at a time from a shared counter: a long motion does not hold up a
    // thread's whole share, and which thread samples a motion does not change its bits.
    std::atomic<std::size_t> next{0};
    std::exception_ptr failure;
    std::atomic<bool> failed{false};
    auto work = [&] {
        for (std::size_t m; !failed.load() && (m = next.fetch_add(1)) < motions.size();) {
            try {
                sample_checked(*motions[m], times, step, body_frame, rows_from(out, m * times.size()));
            } catch (...) {
                if (!failed.exchange(true)) failure = std::current_exception();
            }
        }
    };
    std::vector<std::thread> helpers;
    for (std::size_t i = 1; i < count; ++i) helpers.emplace_back(work);
    work();
    for (std::thread& t : helpers) t.join();
    if (failure) std::rethrow_exception(failure);
}

}  // namespace scriptmotion
