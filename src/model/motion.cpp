// motion.cpp: see motion.h.
#include "model/motion.h"

#include <algorithm>

namespace rheo {

void Motion::pose(double t, Vec3& origin, double& theta) const {
    if (servo.active) {
        origin = servo.origin;
        theta = servo.theta;
        return;
    }
    origin = origin0;
    theta = theta0;
    for (const MotionSegment& s : segments) {
        const double d = std::clamp(t - s.t0, 0.0, s.t1 - s.t0);
        if (d <= 0.0) break;
        origin += d * s.velocity;
        theta += d * s.omega;
    }
}

int Motion::segment_at(double t) const {
    for (std::size_t k = 0; k < segments.size(); ++k)
        if (t >= segments[k].t0 && t < segments[k].t1) return static_cast<int>(k);
    return -1;
}

void Motion::velocity(double t, Vec3& v, double& omega) const {
    if (servo.active) {
        v = -servo.speed * servo.axis;
        omega = servo.omega;
        return;
    }
    const int k = segment_at(t);
    v = k >= 0 ? segments[k].velocity : Vec3{};
    omega = k >= 0 ? segments[k].omega : 0.0;
}

}  // namespace rheo
