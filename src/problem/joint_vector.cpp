#include "burstar/problem/joint_vector.h"

#include "burstar/problem/euler_angles.h"

#include <cmath>
#include <typeinfo>

#include <Eigen/Geometry>
#include <boost/math/constants/constants.hpp>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/base/spaces/SE3StateSpace.h>
#include <ompl/base/spaces/SO2StateSpace.h>
#include <ompl/base/spaces/SO3StateSpace.h>
#include <ompl/util/Exception.h>

namespace ob = ompl::base;

namespace burstar
{
    JointVectorMap::JointVectorMap(const ob::StateSpacePtr &space)
    {
        std::string unsupported;
        if (!space || !supports(space, &unsupported))
            throw ompl::Exception("burstar: state space '" + unsupported +
                                  "' is not supported: expected RealVectorStateSpace, SO2StateSpace, SO3StateSpace "
                                  "or a CompoundStateSpace of these (SE2StateSpace, SE3StateSpace)");
        std::vector<unsigned int> path;
        collect(space, path, false);
    }

    bool JointVectorMap::supports(const ob::StateSpacePtr &space, std::string *unsupportedName)
    {
        if (!space)
        {
            if (unsupportedName)
                *unsupportedName = "<null>";
            return false;
        }
        if (space->getType() == ob::STATE_SPACE_REAL_VECTOR || space->getType() == ob::STATE_SPACE_SO2 ||
            space->getType() == ob::STATE_SPACE_SO3)
            return true;
        // Subclasses of SE2/SE3 (Dubins, Reeds-Shepp) interpolate along curves of their own, not along the
        // straight joint-vector lines that the lattice's edges and burs are.
        const bool subclassedBody =
            (space->getType() == ob::STATE_SPACE_SE2 && typeid(*space) != typeid(ob::SE2StateSpace)) ||
            (space->getType() == ob::STATE_SPACE_SE3 && typeid(*space) != typeid(ob::SE3StateSpace));
        if (space->isCompound() && !subclassedBody)
        {
            for (const auto &sub : space->as<ob::CompoundStateSpace>()->getSubspaces())
                if (!supports(sub, unsupportedName))
                    return false;
            return true;
        }
        if (unsupportedName)
            *unsupportedName = space->getName() + " (type " + std::to_string(space->getType()) +
                               (subclassedBody ? ", a subclass of SE2StateSpace/SE3StateSpace with an "
                                                 "interpolation of its own" :
                                                 "") +
                               ")";
        return false;
    }

    void JointVectorMap::addDimension(double lower, double upper, bool wraps, bool translation, bool euler)
    {
        lower_.push_back(lower);
        upper_.push_back(upper);
        wraps_.push_back(wraps ? 1 : 0);
        translation_.push_back(translation ? 1 : 0);
        euler_.push_back(euler ? 1 : 0);
    }

    void JointVectorMap::collect(const ob::StateSpacePtr &space, std::vector<unsigned int> &path, bool rigidBody)
    {
        constexpr double kPi = boost::math::constants::pi<double>();
        if (space->isCompound())
        {
            const bool body = space->getType() == ob::STATE_SPACE_SE2 || space->getType() == ob::STATE_SPACE_SE3;
            const auto &subs = space->as<ob::CompoundStateSpace>()->getSubspaces();
            for (unsigned int i = 0; i < subs.size(); ++i)
            {
                path.push_back(i);
                collect(subs[i], path, body);
                path.pop_back();
            }
            return;
        }
        if (space->getType() == ob::STATE_SPACE_SO2)
        {
            leaves_.push_back({path, Kind::SO2, 0, size()});
            addDimension(-kPi, kPi, true, false, false);
            return;
        }
        if (space->getType() == ob::STATE_SPACE_SO3)
        {
            leaves_.push_back({path, Kind::SO3, 0, size()});
            for (int k = 0; k < 3; ++k)
                addDimension(-kPi, kPi, true, false, true);
            return;
        }
        const auto *rv = space->as<ob::RealVectorStateSpace>();
        const auto &bounds = rv->getBounds();
        for (unsigned int d = 0; d < rv->getDimension(); ++d)
        {
            leaves_.push_back({path, Kind::RealVector, d, size()});
            addDimension(bounds.low[d], bounds.high[d], false, rigidBody, false);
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
        for (const Leaf &leaf : leaves_)
        {
            const ob::State *s = leafState(state, leaf);
            switch (leaf.kind)
            {
                case Kind::RealVector:
                    out[leaf.first] = s->as<ob::RealVectorStateSpace::StateType>()->values[leaf.dimension];
                    break;
                case Kind::SO2:
                    out[leaf.first] = s->as<ob::SO2StateSpace::StateType>()->value;
                    break;
                case Kind::SO3:
                {
                    const auto *r = s->as<ob::SO3StateSpace::StateType>();
                    euler::fromQuaternion(Eigen::Quaterniond(r->w, r->x, r->y, r->z), out + leaf.first);
                    break;
                }
            }
        }
    }

    void JointVectorMap::fromVector(const double *in, ob::State *state) const
    {
        constexpr double kPi = boost::math::constants::pi<double>();
        for (const Leaf &leaf : leaves_)
        {
            ob::State *s = leafState(state, leaf);
            switch (leaf.kind)
            {
                case Kind::RealVector:
                    s->as<ob::RealVectorStateSpace::StateType>()->values[leaf.dimension] = in[leaf.first];
                    break;
                case Kind::SO2:
                {
                    // SO2 states live in [-pi, pi).
                    double v = std::remainder(in[leaf.first], 2.0 * kPi);
                    if (v >= kPi)
                        v -= 2.0 * kPi;
                    s->as<ob::SO2StateSpace::StateType>()->value = v;
                    break;
                }
                case Kind::SO3:
                {
                    const Eigen::Quaterniond q = euler::toQuaternion(in + leaf.first);
                    auto *r = s->as<ob::SO3StateSpace::StateType>();
                    r->w = q.w();
                    r->x = q.x();
                    r->y = q.y();
                    r->z = q.z();
                    break;
                }
            }
        }
    }

    std::vector<double> JointVectorMap::toVector(const ob::State *state) const
    {
        std::vector<double> out(size());
        toVector(state, out.data());
        return out;
    }
}  // namespace burstar
