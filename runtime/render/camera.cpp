#include "render/camera.h"

#include <algorithm>
#include <cmath>

namespace tether::render {

namespace {

constexpr double kPi = 3.14159265358979323846;

Vec3 sub(const Vec3 &a, const Vec3 &b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
Vec3 add_scaled(const Vec3 &a, double s, const Vec3 &b) { return {a[0] + s * b[0], a[1] + s * b[1], a[2] + s * b[2]}; }
double dot(const Vec3 &a, const Vec3 &b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vec3 cross(const Vec3 &a, const Vec3 &b) {
    return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
double length(const Vec3 &a) { return std::sqrt(dot(a, a)); }
Vec3 unit(const Vec3 &a) {
    const double l = length(a);
    return {a[0] / l, a[1] / l, a[2] / l};
}

}  // namespace

bool check_camera(const Camera &c, std::string *error) {
    const Vec3 view = sub(c.target, c.eye);
    const char *problem = !(c.fov_degrees > 0 && c.fov_degrees < 180) ? "the field of view must be in (0, 180) degrees"
                          : !(length(view) > 0)                       ? "the eye is at the target"
                          : !(length(c.up) > 0)                       ? "up has zero length"
                          : !(length(cross(unit(view), unit(c.up))) > 1e-6) ? "up is along the view direction"
                                                                            : nullptr;
    if (problem) *error = problem;
    return !problem;
}

Camera fit_camera(const Points &points, double aspect, Vec3 up) {
    Vec3 lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
    for (const auto &p : points) {
        if (!std::isfinite(p[0]) || !std::isfinite(p[1]) || !std::isfinite(p[2])) continue;
        for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], double(p[k])), hi[k] = std::max(hi[k], double(p[k]));
    }
    if (lo[0] > hi[0]) lo = hi = {0, 0, 0};
    const Vec3 centre = {(lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, (lo[2] + hi[2]) / 2};
    const double half = std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]}) / 2;

    // "In front" is +z, or +x when up is along z: a direction across up.
    up = unit(up);
    Vec3 front = std::fabs(up[2]) < 0.9 ? Vec3{0, 0, 1} : Vec3{1, 0, 0};
    front = unit(add_scaled(front, -dot(front, up), up));
    const Vec3 right = cross(up, front);
    const Vec3 toward_eye = unit(add_scaled(add_scaled(front, 0.4, right), 0.35, up));

    Camera camera;
    camera.up = up;
    camera.target = centre;
    camera.eye = add_scaled(centre, 1, toward_eye);  // the direction; the distance is found below
    const CameraFrame frame(camera);
    const double ty = 0.9 * std::tan(camera.fov_degrees * kPi / 360), tx = ty * aspect;
    // Nothing, or a single point, is framed as a metre around it.
    double distance = half > 1e-6 ? 0 : 0.5 / ty;
    for (const auto &p : points) {
        const Vec3 o = {p[0] - centre[0], p[1] - centre[1], p[2] - centre[2]};
        // The point's depth, distance + o·forward, must be at least |x|/tx and |y|/ty.
        const double need = std::max(std::fabs(dot(o, frame.right())) / tx, std::fabs(dot(o, frame.up())) / ty);
        if (std::isfinite(need)) distance = std::max(distance, std::max(need, 0.05 * half) - dot(o, frame.forward()));
    }
    camera.eye = add_scaled(centre, distance, toward_eye);
    return camera;
}

CameraFrame::CameraFrame(const Camera &c) : eye_(c.eye) {
    forward_ = unit(sub(c.target, c.eye));
    right_ = unit(cross(forward_, c.up));
    up_ = cross(right_, forward_);
    near_ = std::max(1e-9, 1e-3 * length(sub(c.target, c.eye)));
}

Vec3 CameraFrame::to_camera(const float p[3]) const {
    const Vec3 o = {p[0] - eye_[0], p[1] - eye_[1], p[2] - eye_[2]};
    return {dot(o, right_), dot(o, up_), dot(o, forward_)};
}

Vec3 CameraFrame::ray(const float p[3]) const { return unit({p[0] - eye_[0], p[1] - eye_[1], p[2] - eye_[2]}); }

}  // namespace tether::render
