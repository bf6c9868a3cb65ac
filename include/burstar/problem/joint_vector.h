#pragma once

#include <string>
#include <vector>

#include <ompl/base/StateSpace.h>

namespace burstar
{
    /// Maps OMPL states of a joint space (RealVectorStateSpace, SO2StateSpace, SO3StateSpace, or a
    /// CompoundStateSpace of these such as SE2StateSpace and SE3StateSpace, nested to any depth) to flat vectors
    /// of joint values and back, in the order of the space's dimensions. An SO3 component takes three dimensions,
    /// the yaw, pitch and roll of burstar::euler (problem/euler_angles.h), each wrapping around. Throws
    /// ompl::Exception naming the space for any other kind of space.
    class JointVectorMap
    {
    public:
        explicit JointVectorMap(const ompl::base::StateSpacePtr &space);

        std::size_t size() const { return lower_.size(); }

        /// For each dimension: its bounds and whether it wraps around (SO2, bounds [-pi, pi)).
        const std::vector<double> &lower() const { return lower_; }
        const std::vector<double> &upper() const { return upper_; }
        bool wraps(std::size_t i) const { return wraps_[i] != 0; }
        /// Whether dimension i is a position of a rigid body: a RealVector component of an SE2 or SE3 space,
        /// whose unit is the problem's length, not radians.
        bool isTranslation(std::size_t i) const { return translation_[i] != 0; }
        /// Whether dimension i is one of an SO3 component's three angles.
        bool isEulerAngle(std::size_t i) const { return euler_[i] != 0; }

        void toVector(const ompl::base::State *state, double *out) const;
        void fromVector(const double *in, ompl::base::State *state) const;
        std::vector<double> toVector(const ompl::base::State *state) const;

        /// True for the spaces this class can map.
        static bool supports(const ompl::base::StateSpacePtr &space, std::string *unsupportedName = nullptr);

    private:
        enum class Kind : char
        {
            RealVector,
            SO2,
            SO3
        };
        struct Leaf
        {
            std::vector<unsigned int> path;  ///< component indices from the root compound to the leaf
            Kind kind;
            unsigned int dimension;  ///< RealVector: the component's dimension
            std::size_t first;       ///< index of the leaf's first value in the joint vector
        };

        void collect(const ompl::base::StateSpacePtr &space, std::vector<unsigned int> &path, bool rigidBody);
        void addDimension(double lower, double upper, bool wraps, bool translation, bool euler);
        static const ompl::base::State *leafState(const ompl::base::State *state, const Leaf &leaf);
        static ompl::base::State *leafState(ompl::base::State *state, const Leaf &leaf);

        std::vector<Leaf> leaves_;
        std::vector<double> lower_;
        std::vector<double> upper_;
        std::vector<char> wraps_;
        std::vector<char> translation_;
        std::vector<char> euler_;
    };
}  // namespace burstar
