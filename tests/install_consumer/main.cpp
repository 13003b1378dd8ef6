// A program embedding scriptmotion as a simulator would, built against an installed copy
// (tests/install_test.sh). It prints the states of SPEC at N evenly spaced times as CSV with
// every column, in eval's format, by one of three routes:
//   at      Motion::at(t, hint) one time after another (a simulator's fixed-step loop)
//   sample  Motion::sample, the batch call
//   writer  Sampler::run into the library's CSV writer, as eval does
// Usage: consumer SPEC N at|sample|writer   (a line about the curves goes to stderr)
// The first two format the numbers here, and read State::speed() here: whatever flags this
// program is compiled with, the bytes must be `eval SPEC --samples N --columns <all>`'s.
#include <scriptmotion/base/number_format.hpp>
#include <scriptmotion/scriptmotion.hpp>

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

namespace {

using scriptmotion::Column;
using scriptmotion::State;

double column_value(const State& s, Column c) {
    switch (c) {
        case Column::t: return s.time;
        case Column::px: return s.position.x;
        case Column::py: return s.position.y;
        case Column::pz: return s.position.z;
        case Column::vx: return s.velocity.x;
        case Column::vy: return s.velocity.y;
        case Column::vz: return s.velocity.z;
        case Column::ax: return s.acceleration.x;
        case Column::ay: return s.acceleration.y;
        case Column::az: return s.acceleration.z;
        case Column::qw: return s.orientation.w;
        case Column::qx: return s.orientation.x;
        case Column::qy: return s.orientation.y;
        case Column::qz: return s.orientation.z;
        case Column::wx: return s.angular_velocity.x;
        case Column::wy: return s.angular_velocity.y;
        case Column::wz: return s.angular_velocity.z;
        case Column::alphax: return s.angular_acceleration.x;
        case Column::alphay: return s.angular_acceleration.y;
        case Column::alphaz: return s.angular_acceleration.z;
        case Column::s: return s.distance;
        case Column::u: return s.path_parameter;
        case Column::speed: return s.speed();
    }
    return 0;
}

// Rows as eval writes them, with the quaternion's sign made continuous as Sampler does (the
// sign test is this program's arithmetic, but it decides only where consecutive orientations
// are half a turn apart, which no example's samples are).
void print_rows(const std::vector<State>& states) {
    const std::vector<Column> columns = scriptmotion::parse_columns(scriptmotion::column_names(","));
    std::string out = scriptmotion::column_names(",") + "\n";
    scriptmotion::Quat previous;
    bool first = true;
    for (State s : states) {
        const scriptmotion::Quat& q = s.orientation;
        const double sign_test = first ? q.w : q.w * previous.w + q.x * previous.x + q.y * previous.y + q.z * previous.z;
        if (sign_test < 0) s.orientation = -s.orientation;
        previous = s.orientation;
        first = false;
        for (std::size_t i = 0; i < columns.size(); ++i) {
            char number[scriptmotion::kMaxNumberChars];
            if (i > 0) out += ',';
            out.append(number, scriptmotion::write_number(number, column_value(s, columns[i])));
        }
        out += '\n';
    }
    std::fwrite(out.data(), 1, out.size(), stdout);
}

// What a simulator might show of the curves themselves, by the public PolynomialPiece::jet:
// the path's ends and the timing curve's (t, s) at its ends. (With the evaluation inline in
// the header, this program's copy, compiled with its own flags, would also be the one the
// library's calls reach at link time.)
void describe_curves(const scriptmotion::Motion& motion) {
    const auto& path = motion.arc_length().path().pieces;
    const auto& timing = motion.timing().curve().pieces;
    const auto start = path.front().jet(0).value, end = path.back().jet(1).value;
    const auto t_start = timing.front().jet(0).value, t_end = timing.back().jet(1).value;
    std::fprintf(stderr, "path from (%g, %g, %g) to (%g, %g, %g); timing from (t %g, s %g) to (t %g, s %g)\n", start[0],
                 start[1], start[2], end[0], end[1], end[2], t_start[0], t_start[1], t_end[0], t_end[1]);
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 4) return 2;
    try {
        const scriptmotion::Motion motion = scriptmotion::build_motion(scriptmotion::load_spec(argv[1]));
        const auto n = static_cast<std::size_t>(std::atol(argv[2]));
        const std::string route = argv[3];
        describe_curves(motion);
        const scriptmotion::SampleTimes times = scriptmotion::SampleTimes::evenly(motion.start_time(), motion.end_time(), n);
        std::vector<double> time_list(times.size());
        for (std::size_t k = 0; k < times.size(); ++k) time_list[k] = times[k];
        std::vector<State> states(times.size());
        if (route == "at") {
            scriptmotion::SampleHint hint;  // warm start: the loop moves forward in time
            for (std::size_t k = 0; k < time_list.size(); ++k) states[k] = motion.at(time_list[k], hint);
            print_rows(states);
        } else if (route == "sample") {
            motion.sample(time_list, states);
            print_rows(states);
        } else if (route == "writer") {
            scriptmotion::WriterOptions options;
            options.columns = scriptmotion::parse_columns(scriptmotion::column_names(","));
            const auto writer = scriptmotion::make_delimited_writer(std::cout, options, ',');
            scriptmotion::Sampler(motion).run(times, *writer);
            writer->finish();
        } else {
            return 2;
        }
    } catch (const std::exception& e) {
        std::fprintf(stderr, "%s\n", e.what());
        return 2;
    }
    return 0;
}
