#include "burstar/problem/joint_vector.h"

#include <cmath>

#include <boost/math/constants/constants.hpp>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SO2StateSpace.h>
#include <ompl/util/Exception.h>

namespace ob = ompl::base;

namespace burstar
{
    JointVectorMap::JointVectorMap(const ob::StateSpacePtr &space)
    {
        std::string unsupported;
        if (!space || !supports(space, &unsupported))
            throw ompl::Exception("burstar: state space '" + unsupported +
                                  "' is not supported: expected RealVectorStateSpace, SO2StateSpace or a "
                                  "CompoundStateSpace of these");
        std::vector<unsigned int> path;
        collect(space, path);
    }

    bool JointVectorMap::supports(const ob::StateSpacePtr &space, std::string *unsupportedName)
    {
        if (!space)
        {
            if (unsupportedName)
                *unsupportedName = "<null>";
            return false;
        }
        if (space->getType() == ob::STATE_SPACE_REAL_VECTOR || space->getType() == ob::STATE_SPACE_SO2)
            return true;
        if (space->isCompound())
        {
            for (const auto &sub : space->as<ob::CompoundStateSpace>()->getSubspaces())
                if (!supports(sub, unsupportedName))
                    return false;
            return true;
        }
        if (unsupportedName)
            *unsupportedName = space->getName() + " (type " + std::to_string(space->getType()) + ")";
        return false;
    }

    void JointVectorMap::collect(const ob::StateSpacePtr &space, std::vector<unsigned int> &path)
    {
        if (space->isCompound())
        {
            const auto &subs = space->as<ob::CompoundStateSpace>()->getSubspaces();
            for (unsigned int i = 0; i < subs.size(); ++i)
            {
                path.push_back(i);
                collect(subs[i], path);
                path.pop_back();
            }
            return;
        }
        if (space->getType() == ob::STATE_SPACE_SO2)
        {
            leaves_.push_back({path, Kind::SO2, 0});
            lower_.push_back(-boost::math::constants::pi<double>());
            upper_.push_back(boost::math::constants::pi<double>());
            wraps_.push_back(1);
            return;
        }
        const auto *rv = space->as<ob::RealVectorStateSpace>();
        const auto &bounds = rv->getBounds();
        for (unsigned int d = 0; d < rv->getDimension(); ++d)
        {
            leaves_.push_back({path, Kind::RealVector, d});
            lower_.push_back(bounds.low[d]);
            upper_.push_back(bounds.high[d]);
            wraps_.push_back(0);
        }
    }

    const ob::State *JointVectorMap::leafState(const ob::State *state, const Leaf &leaf)
    {
        for (unsigned int index : leaf.path)
            state = state->as<ob::CompoundState>()->components[index];
        return state;
    }

    ob::State *JointVectorMap::leafState(ob::State *state, const Leaf &leaf)
    {
        for (unsigned int index : leaf.path)
            state = state->as<ob::CompoundState>()->components[index];
        return state;
    }

    void JointVectorMap::toVector(const ob::State *state, double *out) const
    {
        for (std::size_t i = 0; i < leaves_.size(); ++i)
        {
            const Leaf &leaf = leaves_[i];
            const ob::State *s = leafState(state, leaf);
            out[i] = leaf.kind == Kind::SO2 ? s->as<ob::SO2StateSpace::StateType>()->value :
                                              s->as<ob::RealVectorStateSpace::StateType>()->values[leaf.dimension];
        }
    }

    void JointVectorMap::fromVector(const double *in, ob::State *state) const
    {
        for (std::size_t i = 0; i < leaves_.size(); ++i)
        {
            const Leaf &leaf = leaves_[i];
            ob::State *s = leafState(state, leaf);
            if (leaf.kind == Kind::SO2)
            {
                // SO2 states live in [-pi, pi).
                double v = std::remainder(in[i], 2.0 * boost::math::constants::pi<double>());
                if (v >= boost::math::constants::pi<double>())
                    v -= 2.0 * boost::math::constants::pi<double>();
                s->as<ob::SO2StateSpace::StateType>()->value = v;
            }
            else
                s->as<ob::RealVectorStateSpace::StateType>()->values[leaf.dimension] = in[i];
        }
    }

    std::vector<double> JointVectorMap::toVector(const ob::State *state) const
    {
        std::vector<double> out(size());
        toVector(state, out.data());
        return out;
    }
}  // namespace burstar
