#pragma once

// Everything an OMPL application needs from burstar: the planners, the clearance checker with its extension
// interface, the problem loaders and the planner registry.

#include "burstar/collision/clearance_checker.h"
#include "burstar/collision/clearance_provider.h"
#include "burstar/error.h"
#include "burstar/planner_registry.h"
#include "burstar/planners/bur_arastar.h"
#include "burstar/planners/lattice_arastar.h"
#include "burstar/problem/planning_problem.h"
#include "burstar/robot/mesh_loader.h"
#include "burstar/robot/sphere_cover.h"
#include "burstar/robot/spherize.h"
#include "burstar/robot/urdf_loader.h"
#include "burstar/scene/scene.h"
