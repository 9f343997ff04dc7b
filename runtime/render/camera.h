#pragma once
// Where a picture looks from: a pinhole camera with a vertical field of
// view, fitted to a scene or given by it.
#include <array>
#include <string>
#include <vector>

namespace tether::render {

using Vec3 = std::array<double, 3>;

struct Camera {
    Vec3 eye{0, 0, 5}, target{0, 0, 0}, up{0, 1, 0};
    double fov_degrees = 40;  // vertical
};

using Points = std::vector<std::array<float, 3>>;

// The camera that looks at the points' bounding-box centre from in front, a
// little to the right and above (with `up` up), as close as it can while
// every finite point stays inside the middle 90% of a picture of the given
// width/height. With no points, or one, it frames a metre around them.
Camera fit_camera(const Points &points, double aspect, Vec3 up = {0, 1, 0});

// The camera's axes: world points into camera coordinates.
class CameraFrame {
public:
    explicit CameraFrame(const Camera &camera);
    // Right, up, and depth along the view direction.
    Vec3 to_camera(const float p[3]) const;
    // The unit direction from the eye toward p.
    Vec3 ray(const float p[3]) const;
    // Unit: right and up in the picture, forward into it.
    const Vec3 &right() const { return right_; }
    const Vec3 &up() const { return up_; }
    const Vec3 &forward() const { return forward_; }
    // Nearer than this is behind the picture: a thousandth of the way to the target.
    double near() const { return near_; }

private:
    Vec3 eye_, right_, up_, forward_;
    double near_;
};

}  // namespace tether::render

namespace tether::render {

// false with *error saying why the camera cannot take a picture ("the eye is
// at the target", up along the view, a field of view outside (0°, 180°)).
bool check_camera(const Camera &camera, std::string *error);

}  // namespace tether::render
