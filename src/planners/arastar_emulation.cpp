// ARAStarPlanner's emulation of the authors' implementation, piece by piece: the parameters that switch each
// piece, and the space information the search checks collisions in when the parameters ask for a collision
// model other than the problem's (docs/algorithm.md, "The authors' implementation, emulated").
#include <cmath>
#include <set>
#include <sstream>

#include <ompl/base/SpaceInformation.h>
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

        // A bound on how far from the root frame's origin any of the robot's geometry can get, whatever the
        // joint values: along the chain of joint origins, plus prismatic travel, plus the geometry's offset.
        double reachBound(const RobotModel &robot)
        {
            std::vector<double> reach(robot.linkCount(), 0.0);
            double farthest = 0.0;
            for (std::size_t k = 0; k < robot.linkCount(); ++k)
            {
                const Link &link = robot.links()[k];
                double r = link.parent >= 0 ? reach[std::size_t(link.parent)] : 0.0;
                r += link.origin.translation().norm();
                if (link.joint >= 0)
                {
                    const Joint &joint = robot.joints()[std::size_t(link.joint)];
                    if (joint.type == JointType::Prismatic)
                        r += std::max(std::abs(joint.lower), std::abs(joint.upper));
                }
                reach[k] = r;
                for (const Shape &shape : link.shapes)
                    farthest = std::max(farthest, r + shape.pose.translation().norm() + shape.boundingRadius());
            }
            return farthest;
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
        if (!collision_.voxel && !collision_.waypointEdges && collision_.baseRadius == 0.0)
            return;
        if (!exact)
        {
            searchSi_.reset();
            throw ompl::Exception(getName() + ": clearance_model = voxel, edge_check = waypoint and base_radius need "
                                              "burstar's ClearanceValidityChecker (its robot and scene) as the "
                                              "space information's validity checker");
        }
        const std::shared_ptr<const RobotModel> robot =
            collision_.baseRadius > 0.0 ? withBaseRadius(*exact->robotModel(), collision_.baseRadius)
                                        : exact->robotModel();
        auto si = std::make_shared<ob::SpaceInformation>(si_->getStateSpace());
        ob::StateValidityCheckerPtr checker;
        if (collision_.voxel)
        {
            Eigen::Vector3d low, high;
            if (collision_.workspace.empty())
            {
                // Whole cells around the root frame's origin, so that cell centres lie on multiples of the cell
                // side, as they do in the authors' box [-1, 1]^3.
                const double half =
                    collision_.voxelSize * std::ceil((reachBound(*robot) + collision_.voxelMaxDistance) /
                                                     collision_.voxelSize);
                low = Eigen::Vector3d::Constant(-half);
                high = Eigen::Vector3d::Constant(half);
            }
            else
            {
                low = Eigen::Vector3d(collision_.workspace[0], collision_.workspace[1], collision_.workspace[2]);
                high = Eigen::Vector3d(collision_.workspace[3], collision_.workspace[4], collision_.workspace[5]);
            }
            VoxelDistanceField::Options field;
            field.resolution = collision_.voxelSize;
            field.maxDistance = collision_.voxelMaxDistance;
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
        else if (collision_.baseRadius > 0.0)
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
    }
}  // namespace burstar
