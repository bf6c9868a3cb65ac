// The `authors` preset replays the authors' own expansion logs (tests/data/authors_expansion_logs/, 2DoF_EASY at
// 8 degrees, epsilon 10, down to epsilon 1): with burs every one of the 240 expansions in the logged order and
// the logged path; with fixed primitives the first 153 expansions in order and the logged totals, 175 to the
// first solution and 300 in all (what an independent re-implementation of the authors' model reached too;
// ../shared/reference/algorithm.md section 1).

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>

#include "burstar/planners/bur_arastar.h"
#include "burstar/planners/lattice_arastar.h"
#include "config_problems.h"

namespace og = ompl::geometric;

namespace
{
    struct ExpansionLog
    {
        std::vector<double> goal;
        std::vector<std::vector<double>> expanded;  ///< the P: lines, in order
        std::vector<std::vector<double>> solution;  ///< the path after SOLUTION:
    };

    std::vector<double> numbersIn(const std::string &line)
    {
        std::string text = line.substr(line.find('[') + 1);
        text = text.substr(0, text.find(']'));
        for (char &c : text)
            if (c == ',')
                c = ' ';
        std::istringstream in(text);
        std::vector<double> values;
        double v = 0.0;
        while (in >> v)
            values.push_back(v);
        return values;
    }

    ExpansionLog readLog(const std::string &name)
    {
        const std::string file = std::string(BURSTAR_SOURCE_DIR) + "/tests/data/authors_expansion_logs/" + name;
        std::ifstream in(file);
        EXPECT_TRUE(in) << file;
        ExpansionLog log;
        std::string line;
        bool solution = false;
        while (std::getline(in, line))
        {
            if (line.rfind("G:", 0) == 0)
                log.goal = numbersIn(line);
            else if (line.rfind("P:", 0) == 0)
                log.expanded.push_back(numbersIn(line));
            else if (line.rfind("SOLUTION", 0) == 0)
                solution = true;
            else if (solution && line.rfind("[", 0) == 0)
                log.solution.push_back(numbersIn(line));
        }
        return log;
    }

    // The log prints 6 significant digits; distinct states are 8 degrees apart.
    bool sameState(const std::vector<double> &a, const std::vector<double> &b)
    {
        if (a.size() != b.size())
            return false;
        for (std::size_t j = 0; j < a.size(); ++j)
            if (std::abs(a[j] - b[j]) > 1e-5)
                return false;
        return true;
    }

    std::string show(const std::vector<double> &q)
    {
        std::ostringstream text;
        text << "[";
        for (std::size_t j = 0; j < q.size(); ++j)
            text << (j ? ", " : " ") << q[j];
        return text.str() + " ]";
    }

    // How many leading expansions agree.
    std::size_t agreeingPrefix(const std::vector<std::vector<double>> &ours,
                               const std::vector<std::vector<double>> &theirs)
    {
        std::size_t i = 0;
        while (i < ours.size() && i < theirs.size() && sameState(ours[i], theirs[i]))
            ++i;
        return i;
    }

    struct Replay
    {
        std::uint64_t firstSolution{0};
        std::uint64_t total{0};
        std::vector<std::vector<double>> expanded;
        std::vector<std::vector<double>> path;
        double epsilon{0.0};
    };

    template <typename Planner>
    Replay replay()
    {
        auto problem = burstar_test::loadPlanar(2, 1);
        auto planner = std::make_shared<Planner>(problem.setup->getSpaceInformation());
        EXPECT_TRUE(planner->params().setParam("preset", "authors"));
        planner->setWorkspace(problem.request.workspace);
        planner->setEpsilon(10.0);
        planner->setPrimitiveLength(8.0 * M_PI / 180.0);
        planner->setPlanningTime(5.0);
        planner->setRepairTime(1.0);
        planner->recordExpansions(true);
        problem.setup->setPlanner(planner);
        problem.setup->setup();
        problem.setup->solve(7.0);
        Replay result;
        result.firstSolution = planner->firstSolutionExpansions();
        result.total = planner->expansions();
        result.expanded = planner->expansionSequence();
        result.epsilon = planner->currentEpsilon();
        if (problem.setup->haveExactSolutionPath())
            for (const auto *state : problem.setup->getSolutionPath().getStates())
                result.path.push_back(problem.checker->jointMap().toVector(state));
        return result;
    }
}  // namespace

class AuthorsReplay : public ::testing::Test
{
protected:
    void SetUp() override { ompl::msg::setLogLevel(ompl::msg::LOG_ERROR); }
};

TEST_F(AuthorsReplay, TheLogsAreWhatTheTestExpects)
{
    const ExpansionLog burs = readLog("manip_dist.txt"), fixed = readLog("manip.txt");
    EXPECT_EQ(burs.expanded.size(), 240u);
    EXPECT_EQ(fixed.expanded.size(), 300u);
    EXPECT_TRUE(sameState(burs.goal, {2.6415, 0.3}));
    EXPECT_TRUE(sameState(burs.expanded.front(), {0.5, -0.3}));
    EXPECT_FALSE(burs.solution.empty());
}

TEST_F(AuthorsReplay, BursExpandEveryLoggedStateInOrder)
{
    const ExpansionLog log = readLog("manip_dist.txt");
    const Replay ours = replay<burstar::BurARAstar>();
    EXPECT_EQ(ours.firstSolution, 161u);
    EXPECT_EQ(ours.total, 240u);
    EXPECT_DOUBLE_EQ(ours.epsilon, 1.0);
    const std::size_t agree = agreeingPrefix(ours.expanded, log.expanded);
    EXPECT_EQ(agree, log.expanded.size())
        << "expansion " << agree + 1 << ": ours "
        << (agree < ours.expanded.size() ? show(ours.expanded[agree]) : "none") << ", the log's "
        << (agree < log.expanded.size() ? show(log.expanded[agree]) : "none");
    ASSERT_EQ(ours.path.size(), log.solution.size());
    for (std::size_t i = 0; i < ours.path.size(); ++i)
        EXPECT_TRUE(sameState(ours.path[i], log.solution[i])) << "path state " << i << ": " << show(ours.path[i]);
}

TEST_F(AuthorsReplay, FixedPrimitivesExpandTheLoggedStatesInOrderAndAsMany)
{
    const ExpansionLog log = readLog("manip.txt");
    const Replay ours = replay<burstar::LatticeARAstar>();
    EXPECT_EQ(ours.firstSolution, 175u);
    EXPECT_EQ(ours.total, 300u);
    EXPECT_EQ(ours.expanded.size(), log.expanded.size());
    // The order agrees up to the 153rd expansion; after it, states of equal key come out of SMPL's heap in an
    // order the logs do not pin down (ties among states never expanded in the log's first 153).
    const std::size_t agree = agreeingPrefix(ours.expanded, log.expanded);
    std::printf("fixed primitives: the first %zu expansions agree\n", agree);
    EXPECT_GE(agree, 153u) << "expansion " << agree + 1 << ": ours "
                           << (agree < ours.expanded.size() ? show(ours.expanded[agree]) : "none")
                           << ", the log's " << (agree < log.expanded.size() ? show(log.expanded[agree]) : "none");
    ASSERT_EQ(ours.path.size(), log.solution.size());
    for (std::size_t i = 0; i < ours.path.size(); ++i)
        EXPECT_TRUE(sameState(ours.path[i], log.solution[i])) << "path state " << i << ": " << show(ours.path[i]);
}
