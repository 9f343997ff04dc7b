#pragma once
// Where a picture looks from, and how world points land on its pixels: a
// pinhole camera with a vertical field of view, projecting into a rectangle.
#include "render/image.h"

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

// A point seen by the camera: pixel coordinates and distance in front of it.
struct Seen {
    float x, y, depth;
};

class Projection {
public:
    Projection(const Camera &camera, const Rect &viewport);
    // Camera coordinates: right, up, and depth along the view direction.
    Vec3 to_camera(const float p[3]) const;
    Seen to_pixels(const Vec3 &c) const;
    // Points nearer than this are behind the picture; lines are cut there.
    double near() const { return near_; }
    // The unit direction from the eye toward p.
    Vec3 ray(const float p[3]) const;

private:
    Vec3 eye_, right_, up_, forward_;
    double focal_, cx_, cy_, near_;
};

}  // namespace tether::render

namespace tether::render {

// false with *error saying why the camera cannot take a picture ("the eye is
// at the target", up along the view, a field of view outside (0°, 180°)).
bool check_camera(const Camera &camera, std::string *error);

}  // namespace tether::render
