#pragma once

#include <string>
#include <vector>

#include <ompl/base/StateSpace.h>

namespace burstar
{
    /// Maps OMPL states of a joint space (RealVectorStateSpace, SO2StateSpace, or a CompoundStateSpace of these,
    /// nested to any depth) to flat vectors of joint values and back, in the order of the space's dimensions.
    /// Throws ompl::Exception naming the space for any other kind of space.
    class JointVectorMap
    {
    public:
        explicit JointVectorMap(const ompl::base::StateSpacePtr &space);

        std::size_t size() const { return lower_.size(); }

        /// For each dimension: its bounds and whether it wraps around (SO2, bounds [-pi, pi)).
        const std::vector<double> &lower() const { return lower_; }
        const std::vector<double> &upper() const { return upper_; }
        bool wraps(std::size_t i) const { return wraps_[i] != 0; }

        void toVector(const ompl::base::State *state, double *out) const;
        void fromVector(const double *in, ompl::base::State *state) const;
        std::vector<double> toVector(const ompl::base::State *state) const;

        /// True for the spaces this class can map.
        static bool supports(const ompl::base::StateSpacePtr &space, std::string *unsupportedName = nullptr);

    private:
        enum class Kind : char
        {
            RealVector,
            SO2
        };
        struct Leaf
        {
            std::vector<unsigned int> path;  ///< component indices from the root compound to the leaf
            Kind kind;
            unsigned int dimension;
        };

        void collect(const ompl::base::StateSpacePtr &space, std::vector<unsigned int> &path);
        static const ompl::base::State *leafState(const ompl::base::State *state, const Leaf &leaf);
        static ompl::base::State *leafState(ompl::base::State *state, const Leaf &leaf);

        std::vector<Leaf> leaves_;
        std::vector<double> lower_;
        std::vector<double> upper_;
        std::vector<char> wraps_;
    };
}  // namespace burstar
