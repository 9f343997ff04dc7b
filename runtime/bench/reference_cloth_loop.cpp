#include "bench/reference_cloth_loop.h"

#include <cmath>

namespace tether::bench {

ReferenceClothLoop::ReferenceClothLoop(int n, int iterations) : iterations_(iterations) {
    const float h = 1.f / float(n - 1);
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            x_.push_back(float(i) * h), y_.push_back(-float(j) * h), z_.push_back(0);
            w_.push_back(j == 0 && (i == 0 || i == n - 1) ? 0.f : 1.f);
        }
    px_ = x_, py_ = y_, pz_ = z_;
    auto stick = [&](int a, int b) {
        const float dx = x_[b] - x_[a], dy = y_[b] - y_[a], dz = z_[b] - z_[a];
        const float sum = w_[a] + w_[b];
        sticks_.push_back({uint32_t(a), uint32_t(b), dx * dx + dy * dy + dz * dz, w_[a] / sum, w_[b] / sum});
    };
    for (int j = 0; j < n; ++j)
        for (int i = 0; i < n; ++i) {
            const int a = j * n + i;
            if (i < n - 1) stick(a, a + 1);
            if (j < n - 1) stick(a, a + n);
            if (i < n - 1 && j < n - 1) stick(a, a + n + 1);
        }
}

void ReferenceClothLoop::step() {
    const float g = -9.81f * dt_ * dt_;
    for (size_t i = 0; i < x_.size(); ++i) {
        if (w_[i] == 0) continue;
        const float x = x_[i], y = y_[i], z = z_[i];
        x_[i] += x - px_[i], y_[i] += y - py_[i] + g, z_[i] += z - pz_[i];
        px_[i] = x, py_[i] = y, pz_[i] = z;
    }
    for (int k = 0; k < iterations_; ++k)
        for (const Stick &s : sticks_) {
            const float dx = x_[s.b] - x_[s.a], dy = y_[s.b] - y_[s.a], dz = z_[s.b] - z_[s.a];
            const float f = 1 - 2 * s.rest2 / (dx * dx + dy * dy + dz * dz + s.rest2);
            x_[s.a] += s.wa * f * dx, y_[s.a] += s.wa * f * dy, z_[s.a] += s.wa * f * dz;
            x_[s.b] -= s.wb * f * dx, y_[s.b] -= s.wb * f * dy, z_[s.b] -= s.wb * f * dz;
        }
}

double ReferenceClothLoop::rms_stretch() const {
    double sum = 0;
    for (const Stick &s : sticks_) {
        const double dx = x_[s.b] - x_[s.a], dy = y_[s.b] - y_[s.a], dz = z_[s.b] - z_[s.a];
        const double e = std::sqrt(dx * dx + dy * dy + dz * dz) / std::sqrt(double(s.rest2)) - 1;
        sum += e * e;
    }
    return std::sqrt(sum / double(sticks_.size()));
}

}  // namespace tether::bench
