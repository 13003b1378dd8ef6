#pragma once
// The rotation of a motion: one runtime type for every form of the spec's `rotation` section.
//
// A form is one alternative of Rotation::Form; Motion::at() calls Rotation::at() once per
// sample. The dispatch is a switch on the variant's index, inline here: one predictable branch
// per sample, no call through a table and no exception path. Motion::sample() visits the form
// once per call and calls form_at() for it. A new form adds its alternative, its form_at(), its
// case in at(), and its case in build_rotation().

#include <scriptmotion/base/math.hpp>
#include <scriptmotion/rotation/follow_path.hpp>
#include <scriptmotion/rotation/kks_spline.hpp>
#include <scriptmotion/rotation/look_at.hpp>
#include <scriptmotion/rotation/quaternion.hpp>
#include <scriptmotion/rotation/rotation_state.hpp>

#include <algorithm>
#include <utility>
#include <variant>

namespace scriptmotion {

/// rotation.fixed, and no rotation at all (the identity): one orientation, no rates.
struct FixedRotation {
    Quat orientation;  ///< unit, body to world
};

/// The orientation q(t) of a motion and its angular rates.
class Rotation {
public:
    using Form = std::variant<FixedRotation, QuaternionSpline, FollowPathFrame, LookAtPoint>;

    Rotation() = default;  ///< the identity
    explicit Rotation(Form form) : form_(std::move(form)) {}

    /// q, omega and alpha at one time.
    RotationState at(const RotationInput& in) const {
        switch (form_.index()) {
            case 1: return form_at(*std::get_if<1>(&form_), in);
            case 2: return form_at(*std::get_if<2>(&form_), in);
            case 3: return form_at(*std::get_if<3>(&form_), in);
            default: return form_at(*std::get_if<0>(&form_), in);
        }
    }

    /// at() for one known form: a batch loop visits the form once and calls these per sample.
    static RotationState form_at(const FixedRotation& form, const RotationInput&) { return {form.orientation, {}, {}}; }
    static RotationState form_at(const QuaternionSpline& form, const RotationInput& in) {
        // The curve is C2, so the side taken at its knots does not matter.
        return form.at(std::clamp(in.time, in.begin, in.end), in.at_end);
    }
    static RotationState form_at(const FollowPathFrame& form, const RotationInput& in) {
        return form.at(in.tangent, in.curvature, in.curvature_derivative, in.speed, in.acceleration);
    }
    static RotationState form_at(const LookAtPoint& form, const RotationInput& in) {
        // v and a as Motion::at() forms them, so the same bits.
        const Vec3 velocity = in.tangent * in.speed;
        const Vec3 acceleration = in.tangent * in.acceleration + in.curvature * (in.speed * in.speed);
        return form.frame.at(form.target - in.position, -velocity, -acceleration);
    }

    /// True when at() reads dK/ds, which takes C''' of the path (follow_path).
    bool needs_curvature_derivative() const { return form_.index() == 2; }

    /// The form F, or nullptr when the rotation has another form.
    template <class F>
    const F* get() const {
        return std::get_if<F>(&form_);
    }
    const Form& form() const { return form_; }

private:
    Form form_;
};

}  // namespace scriptmotion
