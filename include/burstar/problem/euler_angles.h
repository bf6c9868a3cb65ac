#pragma once

#include <Eigen/Geometry>

namespace burstar
{
    /// The three joint-vector dimensions of an SO(3) rotation (JointVectorMap): yaw, pitch, roll with
    /// R = Rz(yaw) * Ry(pitch) * Rx(roll). Any triple is a rotation, and changing one angle alone by d turns the
    /// body by d about one fixed axis through its origin (eulerAxes), which is also the path OMPL's SO3
    /// interpolation takes between the two ends when |d| < pi: so single-angle steps are certified like
    /// revolute joints and checked like OMPL checks them. A straight line changing several angles at once is not
    /// OMPL's interpolation (a slerp); nothing may be certified along it.
    namespace euler
    {
        /// R = Rz(a[0]) * Ry(a[1]) * Rx(a[2]).
        Eigen::Quaterniond toQuaternion(const double *angles);

        /// The triple with pitch in [-pi/2, pi/2] and yaw, roll in [-pi, pi] for q (any norm but 0). At pitch
        /// +-pi/2 (gimbal lock) roll is 0 and yaw takes the whole turn.
        void fromQuaternion(const Eigen::Quaterniond &q, double *angles);
        /// The same from a rotation matrix.
        void fromRotation(const Eigen::Matrix3d &r, double *angles);

        /// The world-frame unit axes about which changing yaw, pitch and roll alone turns the body at angles.
        void axes(const double *angles, Eigen::Vector3d &yawAxis, Eigen::Vector3d &pitchAxis,
                  Eigen::Vector3d &rollAxis);
    }  // namespace euler
}  // namespace burstar
