#include "burstar/robot/kinematic_chain.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "burstar/robot/robot_model.h"
#include "burstar/robot/sine_cosine.h"

namespace burstar
{
    namespace
    {
        bool sameValue(double a, double b)
        {
            // Bitwise, so that -0 is not taken for +0 (nor a NaN for anything).
            return std::memcmp(&a, &b, sizeof(double)) == 0;
        }

        // out = parent * (rotation, translation), on the 3x4 part only (the last row stays 0 0 0 1); without turns
        // the rotation is the identity and the parent's is copied. Inlined into the loop of placeFrom, which runs
        // once per link and query.
        __attribute__((always_inline)) inline void compose(const Eigen::Isometry3d &parent, bool turns,
                                                           const Eigen::Matrix3d &rotation,
                                                           const Eigen::Vector3d &translation, Eigen::Isometry3d &out)
        {
            const double *p = parent.data();  // column-major 4x4
            const double *r = rotation.data();
            double *o = out.data();
            for (int column = 0; column < 3; ++column)
            {
                if (!turns)
                {
                    for (int row = 0; row < 3; ++row)
                        o[4 * column + row] = p[4 * column + row];
                    continue;
                }
                const double r0 = r[3 * column], r1 = r[3 * column + 1], r2 = r[3 * column + 2];
                o[4 * column] = p[0] * r0 + p[4] * r1 + p[8] * r2;
                o[4 * column + 1] = p[1] * r0 + p[5] * r1 + p[9] * r2;
                o[4 * column + 2] = p[2] * r0 + p[6] * r1 + p[10] * r2;
            }
            const double t0 = translation.x(), t1 = translation.y(), t2 = translation.z();
            o[12] = p[0] * t0 + p[4] * t1 + p[8] * t2 + p[12];
            o[13] = p[1] * t0 + p[5] * t1 + p[9] * t2 + p[13];
            o[14] = p[2] * t0 + p[6] * t1 + p[10] * t2 + p[14];
        }
    }  // namespace

    KinematicChain::KinematicChain(const std::vector<Link> &links, const std::vector<Joint> &joints)
      : links_(links.size()), jointLink_(joints.size()), revolute_(joints.size())
    {
        for (std::size_t j = 0; j < joints.size(); ++j)
        {
            jointLink_[j] = static_cast<std::uint32_t>(joints[j].link);
            revolute_[j] = joints[j].type != JointType::Prismatic;
        }
        for (std::size_t k = 0; k < links.size(); ++k)
        {
            ChainLink &link = links_[k];
            link.parent = links[k].parent;
            link.joint = links[k].joint;
            link.originRotation = links[k].origin.linear();
            link.originTranslation = links[k].origin.translation();
            link.originTurns = !(link.originRotation.array() == Eigen::Matrix3d::Identity().array()).all();
            link.motion = Motion::Fixed;
            link.axisSign = 1.0;
            link.axis = Eigen::Vector3d::UnitZ();
            if (link.joint < 0)
                continue;
            const Joint &joint = joints[static_cast<std::size_t>(link.joint)];
            link.axis = joint.axis;
            if (joint.type == JointType::Prismatic)
                link.motion = Motion::Translate;
            else if (joint.axis.x() == 0.0 && joint.axis.y() == 0.0)
            {
                link.motion = Motion::RotateZ;
                link.axisSign = joint.axis.z() > 0.0 ? 1.0 : -1.0;
            }
            else
                link.motion = Motion::Rotate;
        }
    }

    template <class Turn>
    void KinematicChain::placeFrom(std::size_t first, const double *q, const Turn &turn,
                                   Eigen::Isometry3d *poses) const
    {
        // Links are stored parents first, and a link below joint j comes after j's child link.
        for (std::size_t k = first; k < links_.size(); ++k)
        {
            const ChainLink &link = links_[k];
            Eigen::Isometry3d &pose = poses[k];
            if (link.parent < 0)
            {
                pose.linear() = link.originRotation;
                pose.translation() = link.originTranslation;
            }
            else
                compose(poses[static_cast<std::size_t>(link.parent)], link.originTurns, link.originRotation,
                        link.originTranslation, pose);
            const auto j = static_cast<std::size_t>(link.joint);
            double *m = pose.data();
            switch (link.motion)
            {
                case Motion::Fixed:
                    break;
                case Motion::RotateZ:
                {
                    // pose <- pose * Rot(+-z, q): the first two columns mix.
                    double c, s;
                    turn(j, c, s);
                    s *= link.axisSign;
                    for (int row = 0; row < 3; ++row)
                    {
                        const double x = m[row], y = m[4 + row];
                        m[row] = c * x + s * y;
                        m[4 + row] = c * y - s * x;
                    }
                    break;
                }
                case Motion::Rotate:
                {
                    // Rodrigues: Rot = c I + s [a]x + (1 - c) a a^T.
                    double c, s;
                    turn(j, c, s);
                    const double t = 1.0 - c;
                    const double ax = link.axis.x(), ay = link.axis.y(), az = link.axis.z();
                    Eigen::Matrix3d rotation;
                    rotation << c + t * ax * ax, t * ax * ay - s * az, t * ax * az + s * ay,
                                t * ay * ax + s * az, c + t * ay * ay, t * ay * az - s * ax,
                                t * az * ax - s * ay, t * az * ay + s * ax, c + t * az * az;
                    const Eigen::Matrix3d linear = pose.linear() * rotation;
                    pose.linear() = linear;
                    break;
                }
                case Motion::Translate:
                    pose.translation() += pose.linear() * (q[j] * link.axis);
                    break;
            }
        }
    }

    void KinematicChain::forward(const double *q, Eigen::Isometry3d *poses) const
    {
        const auto turn = [q](std::size_t j, double &c, double &s) { sineCosine(q[j], s, c); };
        placeFrom(0, q, turn, poses);
    }

    std::size_t KinematicChain::update(const double *q, ChainPoses &state) const
    {
        const std::size_t dof = jointLink_.size();
        std::size_t firstLink = links_.size();
        if (state.poses.size() < links_.size())
            state.poses.resize(links_.size(), Eigen::Isometry3d::Identity());
        if (state.cosine.size() < dof)
        {
            state.cosine.resize(dof);
            state.sine.resize(dof);
        }
        if (state.jointValues.size() != dof)
        {
            state.jointValues.assign(dof, std::numeric_limits<double>::quiet_NaN());
            firstLink = 0;
        }
        for (std::size_t j = 0; j < dof; ++j)
        {
            if (sameValue(q[j], state.jointValues[j]))
                continue;
            state.jointValues[j] = q[j];
            if (revolute_[j])
                sineCosine(q[j], state.sine[j], state.cosine[j]);
            firstLink = std::min<std::size_t>(firstLink, jointLink_[j]);
        }
        const double *cosine = state.cosine.data(), *sine = state.sine.data();
        const auto turn = [cosine, sine](std::size_t j, double &c, double &s)
        {
            c = cosine[j];
            s = sine[j];
        };
        placeFrom(firstLink, q, turn, state.poses.data());
        return firstLink;
    }

    std::size_t KinematicChain::firstChangedLink(const ChainPoses &state, const double *q) const
    {
        if (state.jointValues.size() != jointLink_.size())
            return 0;
        std::size_t first = links_.size();
        for (std::size_t j = 0; j < jointLink_.size(); ++j)
            if (!sameValue(q[j], state.jointValues[j]))
                first = std::min<std::size_t>(first, jointLink_[j]);
        return first;
    }

    bool KinematicChain::differsAtMostIn(const ChainPoses &state, const double *q, std::size_t joint) const
    {
        if (state.jointValues.size() != jointLink_.size())
            return false;
        for (std::size_t j = 0; j < jointLink_.size(); ++j)
            if (j != joint && !sameValue(q[j], state.jointValues[j]))
                return false;
        return true;
    }
}  // namespace burstar
