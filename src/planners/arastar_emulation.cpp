// ARAStarPlanner's emulation of the authors' implementation, piece by piece: the parameters that switch each
// piece, and the space information the search checks collisions in when the parameters ask for a collision
// model other than the problem's (docs/algorithm.md, "The authors' implementation, emulated").
#include <cmath>
#include <set>
#include <sstream>

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SO2StateSpace.h>
#include <ompl/util/Exception.h>

#include "burstar/collision/clearance_checker.h"
#include "burstar/collision/voxel_clearance_checker.h"
#include "burstar/planners/arastar_planner.h"
#include "burstar/problem/joint_motion_validator.h"
#include "burstar/problem/waypoint_motion_validator.h"
#include "strict_params.h"

namespace ob = ompl::base;

namespace burstar
{
    namespace
    {
        // The robot with every sphere of the links no joint moves (the base) of the given radius. The
        // self-collision pairs stay the robot's.
        std::shared_ptr<const RobotModel> withBaseRadius(const RobotModel &robot, double radius)
        {
            std::vector<Link> links = robot.links();
            for (std::size_t k = 0; k < links.size(); ++k)
            {
                bool moved = false;
                for (std::size_t j = 0; j < robot.dof() && !moved; ++j)
                    moved = robot.moves(j, k);
                if (moved)
                    continue;
                for (Shape &shape : links[k].shapes)
                    if (shape.type == ShapeType::Sphere)
                        shape.size.x() = radius;
            }
            std::set<std::pair<int, int>> checked;
            for (auto [a, b] : robot.selfCollisionPairs())
                checked.insert({std::min(a, b), std::max(a, b)});
            std::vector<std::pair<int, int>> disabled;
            for (int a = 0; a < int(links.size()); ++a)
                for (int b = a + 1; b < int(links.size()); ++b)
                    if (!checked.count({a, b}))
                        disabled.emplace_back(a, b);
            return std::make_shared<const RobotModel>(robot.name(), links, robot.joints(), disabled);
        }

        // Bounds within this of +-pi are the authors' +-pi (their URDFs write 3.14159).
        constexpr double kPiSlack = 1e-4;
        constexpr double kPi = 3.14159265358979323846;

        // The space with its bounds near +-pi moved to +-pi: a copy of the same structure (RealVector, SO2 and
        // compound spaces, the ones JointVectorMap maps), so that states of either map to the same joint vectors.
        ob::StateSpacePtr widenedToPi(const ob::StateSpacePtr &space)
        {
            // A rigid body's bounds are positions, never the authors' joint limits.
            if (space->getType() == ob::STATE_SPACE_SE2 || space->getType() == ob::STATE_SPACE_SE3)
                return space;
            if (auto *real = dynamic_cast<ob::RealVectorStateSpace *>(space.get()))
            {
                ob::RealVectorBounds bounds = real->getBounds();
                for (std::size_t d = 0; d < bounds.low.size(); ++d)
                {
                    if (std::abs(bounds.low[d] + kPi) < kPiSlack)
                        bounds.low[d] = std::min(bounds.low[d], -kPi);
                    if (std::abs(bounds.high[d] - kPi) < kPiSlack)
                        bounds.high[d] = std::max(bounds.high[d], kPi);
                }
                auto copy = std::make_shared<ob::RealVectorStateSpace>(real->getDimension());
                copy->setBounds(bounds);
                for (unsigned int d = 0; d < real->getDimension(); ++d)
                    copy->setDimensionName(d, real->getDimensionName(d));
                copy->setName(real->getName());
                return copy;
            }
            if (dynamic_cast<ob::SO2StateSpace *>(space.get()))
                return space;
            if (auto *compound = dynamic_cast<ob::CompoundStateSpace *>(space.get()))
            {
                auto copy = std::make_shared<ob::CompoundStateSpace>();
                for (unsigned int i = 0; i < compound->getSubspaceCount(); ++i)
                    copy->addSubspace(widenedToPi(compound->getSubspace(i)), compound->getSubspaceWeight(i));
                copy->setName(compound->getName());
                copy->lock();
                return copy;
            }
            return space;
        }

        std::string joinedNumbers(const std::vector<double> &values)
        {
            std::ostringstream text;
            text.precision(17);
            for (std::size_t i = 0; i < values.size(); ++i)
                text << (i ? "," : "") << values[i];
            return text.str();
        }
    }  // namespace

    void ARAStarPlanner::declareEmulationParams()
    {
        declareParam<std::string>("costs", this, &ARAStarPlanner::setCosts, &ARAStarPlanner::getCosts,
                                  "euclidean,authors");
        declareParam<std::string>("ties", this, &ARAStarPlanner::setTies, &ARAStarPlanner::getTies,
                                  "smaller_h,smpl");
        declareParam<std::string>("incons", this, &ARAStarPlanner::setIncons, &ARAStarPlanner::getIncons,
                                  "once,smpl");
        planner_params::declareTrueFalse(
            *this, "goal_connection_first", [this](bool first) { setGoalConnectionFirst(first); },
            [this] { return getGoalConnectionFirst(); });
        declareParam<std::string>("lattice", this, &ARAStarPlanner::setLattice, &ARAStarPlanner::getLattice,
                                  "anchored,first_state");
        declareParam<std::string>("limits", this, &ARAStarPlanner::setLimits, &ARAStarPlanner::getLimits,
                                  "bounds,pi");
        declareParam<std::string>("clearance_model", this, &ARAStarPlanner::setClearanceModel,
                                  &ARAStarPlanner::getClearanceModel, "exact,voxel");
        declareParam<std::string>("edge_check", this, &ARAStarPlanner::setEdgeCheck, &ARAStarPlanner::getEdgeCheck,
                                  "joint,waypoint");
        declareParam<double>("base_radius", this, &ARAStarPlanner::setBaseRadius, &ARAStarPlanner::getBaseRadius,
                             "0.:0.01:0.2");
        declareParam<double>("voxel_size", this, &ARAStarPlanner::setVoxelSize, &ARAStarPlanner::getVoxelSize,
                             "0.005:0.005:0.1");
        declareParam<double>("voxel_max_distance", this, &ARAStarPlanner::setVoxelMaxDistance,
                             &ARAStarPlanner::getVoxelMaxDistance, "0.1:0.1:2.");
        params().declareParam<std::string>(
            "workspace", [this](const std::string &box) { setWorkspace(box); }, [this] { return getWorkspace(); });
    }

    void ARAStarPlanner::setCosts(const std::string &costs)
    {
        if (costs != "euclidean" && costs != "authors")
            throw ompl::Exception(getName() + ": costs: expected 'euclidean' or 'authors', got '" + costs + "'");
        const bool authors = costs == "authors";
        graphOptions_.edgeCost = authors ? EdgeCost::AuthorsL1 : EdgeCost::Euclidean;
        heuristicScale_ = authors ? 1000.0 : 1.0;
        truncateHeuristic_ = authors;
        searchOptions_.truncateInflatedHeuristic = authors;
    }

    std::string ARAStarPlanner::getCosts() const
    {
        return graphOptions_.edgeCost == EdgeCost::AuthorsL1 ? "authors" : "euclidean";
    }

    void ARAStarPlanner::setTies(const std::string &ties)
    {
        if (ties != "smaller_h" && ties != "smpl")
            throw ompl::Exception(getName() + ": ties: expected 'smaller_h' or 'smpl', got '" + ties + "'");
        searchOptions_.tieBreak = ties == "smpl" ? ARAStar::TieBreak::None : ARAStar::TieBreak::SmallerHeuristic;
    }

    std::string ARAStarPlanner::getTies() const
    {
        return searchOptions_.tieBreak == ARAStar::TieBreak::None ? "smpl" : "smaller_h";
    }

    void ARAStarPlanner::setIncons(const std::string &incons)
    {
        if (incons != "once" && incons != "smpl")
            throw ompl::Exception(getName() + ": incons: expected 'once' or 'smpl', got '" + incons + "'");
        searchOptions_.smplIncons = incons == "smpl";
    }

    void ARAStarPlanner::setLattice(const std::string &lattice)
    {
        if (lattice != "anchored" && lattice != "first_state")
            throw ompl::Exception(getName() + ": lattice: expected 'anchored' or 'first_state', got '" + lattice +
                                  "'");
        graphOptions_.lattice =
            lattice == "first_state" ? JointLattice::Identity::FirstState : JointLattice::Identity::AnchoredGrid;
    }

    std::string ARAStarPlanner::getLattice() const
    {
        return graphOptions_.lattice == JointLattice::Identity::FirstState ? "first_state" : "anchored";
    }

    void ARAStarPlanner::setClearanceModel(const std::string &model)
    {
        if (model != "exact" && model != "voxel")
            throw ompl::Exception(getName() + ": clearance_model: expected 'exact' or 'voxel', got '" + model + "'");
        collision_.voxel = model == "voxel";
    }

    void ARAStarPlanner::setLimits(const std::string &limits)
    {
        if (limits != "bounds" && limits != "pi")
            throw ompl::Exception(getName() + ": limits: expected 'bounds' or 'pi', got '" + limits + "'");
        collision_.piLimits = limits == "pi";
    }

    void ARAStarPlanner::setEdgeCheck(const std::string &check)
    {
        if (check != "joint" && check != "waypoint")
            throw ompl::Exception(getName() + ": edge_check: expected 'joint' or 'waypoint', got '" + check + "'");
        collision_.waypointEdges = check == "waypoint";
    }

    void ARAStarPlanner::setBaseRadius(double metres)
    {
        if (!(metres >= 0.0) || !std::isfinite(metres))
            throw ompl::Exception(getName() + ": base_radius: expected a finite radius >= 0 (metres; 0 = the "
                                              "robot's own)");
        collision_.baseRadius = metres;
    }

    void ARAStarPlanner::setVoxelSize(double metres)
    {
        if (!(metres > 0.0) || !std::isfinite(metres))
            throw ompl::Exception(getName() + ": voxel_size: expected a finite cell side > 0 (metres)");
        collision_.voxelSize = metres;
    }

    void ARAStarPlanner::setVoxelMaxDistance(double metres)
    {
        if (!(metres > 0.0) || !std::isfinite(metres))
            throw ompl::Exception(getName() + ": voxel_max_distance: expected a finite distance > 0 (metres)");
        collision_.voxelMaxDistance = metres;
    }

    void ARAStarPlanner::setWorkspace(const std::string &box)
    {
        std::vector<double> values;
        std::string text = box;
        for (char &c : text)
            if (c == ',')
                c = ' ';
        std::istringstream in(text);
        std::string token;
        while (in >> token)
        {
            std::size_t used = 0;
            double value = 0.0;
            try
            {
                value = std::stod(token, &used);
            }
            catch (const std::exception &)
            {
                used = 0;
            }
            if (used != token.size() || !std::isfinite(value))
                throw ompl::Exception(getName() + ": workspace: '" + token + "' is not a number");
            values.push_back(value);
        }
        try
        {
            setWorkspace(values);
        }
        catch (const ompl::Exception &)
        {
            throw ompl::Exception(getName() + ": workspace: expected min_x,min_y,min_z,max_x,max_y,max_z with each "
                                              "minimum below its maximum, or nothing (the robot's reach), got '" +
                                  box + "'");
        }
    }

    void ARAStarPlanner::setWorkspace(const std::vector<double> &box)
    {
        if (!box.empty() && (box.size() != 6 || !(box[0] < box[3] && box[1] < box[4] && box[2] < box[5])))
            throw ompl::Exception(getName() + ": workspace: expected six numbers, min_x,min_y,min_z,max_x,max_y,"
                                              "max_z, each minimum below its maximum, or none");
        collision_.workspace = box;
    }

    std::string ARAStarPlanner::getWorkspace() const
    {
        return joinedNumbers(collision_.workspace);
    }

    void ARAStarPlanner::ensureSearchSpace()
    {
        if (searchSi_ && searchSiSettings_ == collision_)
            return;
        const auto *exact = dynamic_cast<const ClearanceValidityChecker *>(si_->getStateValidityChecker().get());
        searchRobot_ = exact ? exact->robotModel() : nullptr;
        searchSiSettings_ = collision_;
        searchSi_ = si_;
        searchMap_ = std::make_unique<JointVectorMap>(si_->getStateSpace());
        if (!collision_.voxel && !collision_.waypointEdges && !collision_.piLimits && collision_.baseRadius == 0.0)
            return;
        if (!exact)
        {
            searchSi_.reset();
            throw ompl::Exception(getName() + ": clearance_model = voxel, edge_check = waypoint, limits = pi and "
                                              "base_radius need burstar's ClearanceValidityChecker (its robot and "
                                              "scene) as the space information's validity checker");
        }
        const std::shared_ptr<const RobotModel> robot =
            collision_.baseRadius > 0.0 ? withBaseRadius(*exact->robotModel(), collision_.baseRadius)
                                        : exact->robotModel();
        auto si = std::make_shared<ob::SpaceInformation>(collision_.piLimits ? widenedToPi(si_->getStateSpace())
                                                                             : si_->getStateSpace());
        ob::StateValidityCheckerPtr checker;
        if (collision_.voxel)
        {
            VoxelDistanceField::Options field;
            field.resolution = collision_.voxelSize;
            field.maxDistance = collision_.voxelMaxDistance;
            auto [low, high] = VoxelClearanceChecker::defaultWorkspace(*robot, field);
            if (!collision_.workspace.empty())
            {
                low = Eigen::Vector3d(collision_.workspace[0], collision_.workspace[1], collision_.workspace[2]);
                high = Eigen::Vector3d(collision_.workspace[3], collision_.workspace[4], collision_.workspace[5]);
            }
            try
            {
                checker = std::make_shared<VoxelClearanceChecker>(si, robot, exact->scene(), low, high, field);
            }
            catch (const std::invalid_argument &e)
            {
                searchSi_.reset();
                throw ompl::Exception(getName() + ": voxel field: " + e.what());
            }
        }
        else if (collision_.baseRadius > 0.0 || collision_.piLimits)
            checker = std::make_shared<ClearanceValidityChecker>(si, robot, exact->scene(), exact->options());
        else
            checker = si_->getStateValidityChecker();
        si->setStateValidityChecker(checker);
        si->setStateValidityCheckingResolution(si_->getStateValidityCheckingResolution());
        if (collision_.waypointEdges)
            si->setMotionValidator(std::make_shared<WaypointMotionValidator>(si, *robot));
        else
            si->setMotionValidator(std::make_shared<JointMotionValidator>(si));
        si->setup();
        searchSi_ = si;
        searchRobot_ = robot;
        searchMap_ = std::make_unique<JointVectorMap>(si->getStateSpace());
    }
}  // namespace burstar
