#include "burstar/problem/euler_angles.h"

#include <cmath>

namespace burstar
{
    namespace euler
    {
        Eigen::Quaterniond toQuaternion(const double *angles)
        {
            return Eigen::AngleAxisd(angles[0], Eigen::Vector3d::UnitZ()) *
                   Eigen::AngleAxisd(angles[1], Eigen::Vector3d::UnitY()) *
                   Eigen::AngleAxisd(angles[2], Eigen::Vector3d::UnitX());
        }

        void fromQuaternion(const Eigen::Quaterniond &q, double *angles)
        {
            fromRotation(q.normalized().toRotationMatrix(), angles);
        }

        void fromRotation(const Eigen::Matrix3d &r, double *angles)
        {
            // r(2,0) = -sin(pitch); clamped because rounding may take it just past 1.
            const double s = std::max(-1.0, std::min(1.0, -r(2, 0)));
            angles[1] = std::asin(s);
            if (std::abs(s) > 1.0 - 1e-12)
            {
                // Gimbal lock: only yaw - roll (pitch +pi/2) or yaw + roll (-pi/2) is defined.
                angles[2] = 0.0;
                angles[0] = std::atan2(-r(0, 1), r(1, 1));
                return;
            }
            angles[0] = std::atan2(r(1, 0), r(0, 0));
            angles[2] = std::atan2(r(2, 1), r(2, 2));
        }

        void axes(const double *angles, Eigen::Vector3d &yawAxis, Eigen::Vector3d &pitchAxis,
                  Eigen::Vector3d &rollAxis)
        {
            const Eigen::AngleAxisd yaw(angles[0], Eigen::Vector3d::UnitZ());
            const Eigen::AngleAxisd pitch(angles[1], Eigen::Vector3d::UnitY());
            yawAxis = Eigen::Vector3d::UnitZ();
            pitchAxis = yaw * Eigen::Vector3d::UnitY();
            rollAxis = (yaw * pitch) * Eigen::Vector3d::UnitX();
        }
    }  // namespace euler
}  // namespace burstar
