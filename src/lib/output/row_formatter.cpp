#include "output/row_formatter.hpp"

namespace scriptmotion {

const std::vector<double>& RowFormatter::values(const State& state) {
    const BodyFrameRates rates = body_frame_ ? body_frame_rates(state)
                                             : BodyFrameRates{state.angular_velocity, state.angular_acceleration};
    const Vec3 &w = rates.angular_velocity, &alpha = rates.angular_acceleration;
    for (std::size_t i = 0; i < columns_.size(); ++i) {
        double v = 0;
        switch (columns_[i]) {
            case Column::t: v = state.time; break;
            case Column::px: v = state.position.x; break;
            case Column::py: v = state.position.y; break;
            case Column::pz: v = state.position.z; break;
            case Column::vx: v = state.velocity.x; break;
            case Column::vy: v = state.velocity.y; break;
            case Column::vz: v = state.velocity.z; break;
            case Column::ax: v = state.acceleration.x; break;
            case Column::ay: v = state.acceleration.y; break;
            case Column::az: v = state.acceleration.z; break;
            case Column::qw: v = state.orientation.w; break;
            case Column::qx: v = state.orientation.x; break;
            case Column::qy: v = state.orientation.y; break;
            case Column::qz: v = state.orientation.z; break;
            case Column::wx: v = w.x; break;
            case Column::wy: v = w.y; break;
            case Column::wz: v = w.z; break;
            case Column::alphax: v = alpha.x; break;
            case Column::alphay: v = alpha.y; break;
            case Column::alphaz: v = alpha.z; break;
            case Column::s: v = state.distance; break;
            case Column::u: v = state.path_parameter; break;
            case Column::speed: v = state.speed(); break;
        }
        values_[i] = v;
    }
    if (!lengths_.identity()) {
        for (std::size_t i = 0; i < columns_.size(); ++i)
            if (is_length(columns_[i])) values_[i] = lengths_(values_[i]);
    }
    return values_;
}

}  // namespace scriptmotion
