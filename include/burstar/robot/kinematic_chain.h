#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Geometry>

namespace burstar
{
    struct Link;
    struct Joint;

    /// The link poses of one configuration and what they were computed from: KinematicChain::update starts from
    /// them and recomputes only the links below the first joint whose value changed.
    struct ChainPoses
    {
        std::vector<Eigen::Isometry3d> poses;  ///< world pose of every link
        std::vector<double> jointValues;       ///< what poses were computed for; empty: unknown
        std::vector<double> cosine, sine;      ///< of jointValues, per revolute joint

        /// Forgets the configuration: the next update computes every link.
        void invalidate() { jointValues.clear(); }
    };

    /// A robot's links laid out for forward kinematics: per link its parent, its origin and how its joint moves
    /// it (about +-z, about another axis, along an axis, or not at all). One implementation of the chain for
    /// RobotModel::forwardKinematics and for the collision queries' incremental kinematics. Immutable; nothing
    /// it computes allocates once a ChainPoses has its sizes.
    class KinematicChain
    {
    public:
        KinematicChain() = default;
        /// Links stored parents first, as RobotModel keeps them (checked there).
        KinematicChain(const std::vector<Link> &links, const std::vector<Joint> &joints);

        std::size_t linkCount() const { return links_.size(); }
        std::size_t dof() const { return jointLink_.size(); }

        /// World pose of every link at q (dof() values) into poses (linkCount() entries).
        void forward(const double *q, Eigen::Isometry3d *poses) const;

        /// Brings state to q: sizes it on first use, then recomputes only the links below the first joint whose
        /// value differs (bitwise) from state.jointValues. Returns the first link whose pose changed, linkCount()
        /// when none did.
        std::size_t update(const double *q, ChainPoses &state) const;

        /// The first link whose pose update(q, state) would change: 0 when state is unknown, linkCount() when q
        /// is state's configuration.
        std::size_t firstChangedLink(const ChainPoses &state, const double *q) const;

        /// True when state is known and its configuration differs from q in `joint` at most.
        bool differsAtMostIn(const ChainPoses &state, const double *q, std::size_t joint) const;

    private:
        enum class Motion : std::uint8_t
        {
            Fixed,
            RotateZ,  // revolute about +z or -z, the common case: two columns mix
            Rotate,   // revolute about another axis
            Translate
        };
        struct ChainLink
        {
            std::int32_t parent;
            std::int32_t joint;
            Motion motion;
            bool originTurns;  // the origin's rotation is not the identity (URDF rpy not all zero)
            double axisSign;   // RotateZ: +1 or -1
            Eigen::Vector3d axis;
            Eigen::Matrix3d originRotation;
            Eigen::Vector3d originTranslation;
        };

        // The poses of links first, first + 1, ... from their parents'; turn(j, c, s) gives the cosine and sine of
        // revolute joint j's value.
        template <class Turn>
        void placeFrom(std::size_t first, const double *q, const Turn &turn, Eigen::Isometry3d *poses) const;

        std::vector<ChainLink> links_;
        std::vector<std::uint32_t> jointLink_;  // per joint: the link it moves (its child)
        std::vector<char> revolute_;            // per joint
    };
}  // namespace burstar
