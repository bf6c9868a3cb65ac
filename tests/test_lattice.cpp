// JointLattice on the anchored grid, in both of its layouts (cells packed in one word, and joint-wise cells found
// by hash): a long random walk against an independent map from cells to ids, through several table growths
// (with states still moving to the new table): every cell has one state, a move leaves the limits exactly when
// the cell does, wrapping joints close their turn, and a state's values are anchor + cell * spacing bit for bit.

#include <cmath>
#include <cstdint>
#include <map>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "burstar/search/lattice.h"

namespace
{
    using burstar::JointLattice;
    using burstar::kNoState;
    using burstar::StateId;

    struct Grid
    {
        JointLattice::Joints joints;
        std::vector<double> anchor;
        double resolution;
    };

    // `joints` joints of which every third wraps, limits [-1, 1.3] (23 cells at 0.1), anchored off-centre.
    Grid makeGrid(std::size_t joints, double resolution)
    {
        Grid grid;
        for (std::size_t j = 0; j < joints; ++j)
        {
            const bool wraps = j % 3 == 2;
            grid.joints.lower.push_back(wraps ? -M_PI : -1.0);
            grid.joints.upper.push_back(wraps ? M_PI : 1.3);
            grid.joints.wraps.push_back(wraps ? 1 : 0);
            grid.anchor.push_back(wraps ? 0.5 : 0.25 - 0.05 * double(j));
        }
        grid.resolution = resolution;
        return grid;
    }

    class WalkTest : public ::testing::TestWithParam<std::size_t>
    {
    };

    TEST_P(WalkTest, EveryCellOneStateWithItsValues)
    {
        const std::size_t dimension = GetParam();
        const Grid grid = makeGrid(dimension, 0.1);
        JointLattice lattice;
        lattice.reset(grid.joints, grid.anchor.data(), grid.resolution);
        // 5 bits per bounded joint at 0.1 (23-24 cells), 6 per wrapping one (63 per turn): 12 joints fit in a
        // word, 14 do not.
        EXPECT_EQ(lattice.packsCells(), 5 * dimension + dimension / 3 <= 64) << "dimension " << dimension;

        std::vector<std::int32_t> minCell(dimension), maxCell(dimension), perTurn(dimension, 0);
        for (std::size_t j = 0; j < dimension; ++j)
        {
            if (grid.joints.wraps[j])
            {
                perTurn[j] = std::int32_t(std::ceil(2.0 * M_PI / grid.resolution - 1e-9));
                continue;
            }
            minCell[j] = std::int32_t(std::ceil((grid.joints.lower[j] - grid.anchor[j]) / lattice.spacing(j) - 1e-9));
            maxCell[j] = std::int32_t(std::floor((grid.joints.upper[j] - grid.anchor[j]) / lattice.spacing(j) + 1e-9));
        }

        std::map<std::vector<std::int32_t>, StateId> known{{std::vector<std::int32_t>(dimension, 0), 0}};
        std::vector<std::vector<std::int32_t>> cellOf{std::vector<std::int32_t>(dimension, 0)};
        std::mt19937 random(7);
        StateId at = 0;
        std::size_t blocked = 0;
        std::size_t revisits = 0;
        // Off-grid states keep their values (an index in place of a cell): one before the walk, more during it.
        std::map<StateId, std::vector<double>> offGrid;
        std::vector<double> offValues = grid.anchor;
        offGrid[lattice.addOffGrid(offValues.data())] = offValues;
        cellOf.emplace_back();  // an off-grid state has no cell
        std::vector<double> buffer(dimension);
        for (int step = 0; step < 300000; ++step)
        {
            const std::size_t joint = random() % dimension;
            const auto steps = std::int32_t(random() % 5) - 2;
            std::vector<std::int32_t> cell = cellOf[at];
            std::int32_t &c = cell[joint];
            bool inside = true;
            if (perTurn[joint] > 0)
                c = ((c + steps) % perTurn[joint] + perTurn[joint]) % perTurn[joint];
            else
            {
                c += steps;
                inside = c >= minCell[joint] && c <= maxCell[joint];
            }

            bool created = false;
            const StateId next = lattice.neighbour(at, joint, steps, &created);
            if (!inside)
            {
                ASSERT_EQ(next, kNoState) << "step " << step;
                ++blocked;
                continue;
            }
            ASSERT_NE(next, kNoState) << "step " << step;
            ASSERT_EQ(offGrid.count(next), 0u);
            const auto found = known.find(cell);
            if (found == known.end())
            {
                ASSERT_TRUE(created) << "step " << step;
                ASSERT_EQ(next, StateId(lattice.size() - 1));
                known.emplace(cell, next);
                cellOf.push_back(cell);
            }
            else
            {
                ASSERT_FALSE(created) << "step " << step;
                ASSERT_EQ(next, found->second) << "step " << step;
                ++revisits;
            }
            for (std::size_t j = 0; j < dimension; ++j)
            {
                double value = grid.anchor[j] + cell[j] * lattice.spacing(j);
                if (grid.joints.wraps[j])
                    value = std::remainder(value, 2.0 * M_PI);
                ASSERT_EQ(lattice.values(next, buffer.data())[j], value) << "step " << step << ", joint " << j;
                ASSERT_EQ(lattice.target()[j], value) << "step " << step << ", joint " << j;
            }
            ASSERT_TRUE(lattice.onGrid(next));
            // A random walk that wanders off keeps revisiting little: restart it from a random known state now
            // and then, so that lookups of states made long ago are exercised as well.
            at = step % 97 == 0 ? StateId(random() % lattice.size()) : next;
            if (offGrid.count(at))
                at = 0;
            if (step % 10007 == 0)
            {
                for (double &v : offValues)
                    v += 0.001;
                offGrid[lattice.addOffGrid(offValues.data())] = offValues;
                cellOf.emplace_back();
            }
        }
        EXPECT_GT(lattice.size(), 20000u) << "the walk should make tables grow several times";
        EXPECT_GT(revisits, 10000u);
        EXPECT_GT(blocked, 100u);
        EXPECT_EQ(lattice.size(), known.size() + offGrid.size());
        for (const auto &[id, values] : offGrid)
        {
            EXPECT_FALSE(lattice.onGrid(id));
            std::fill(buffer.begin(), buffer.end(), -1.0);
            lattice.copyValues(id, buffer.data());
            EXPECT_EQ(buffer, values) << "off-grid state " << id;
        }
        EXPECT_GT(offGrid.size(), 20u);
    }

    INSTANTIATE_TEST_SUITE_P(PackedAndHashed, WalkTest, ::testing::Values(3, 7, 12, 14, 20));

    TEST(Lattice, MovesAfterAResetReachTheNewGridsValues)
    {
        // neighbour() keeps the values of the state it moved from last; after a reset the same id is another
        // state, anchored elsewhere.
        for (std::size_t dimension : {3u, 14u})
        {
            Grid grid = makeGrid(dimension, 0.1);
            JointLattice lattice;
            lattice.reset(grid.joints, grid.anchor.data(), grid.resolution);
            ASSERT_NE(lattice.neighbour(0, 0, 1), kNoState);
            for (double &a : grid.anchor)
                a += 0.03;
            lattice.reset(grid.joints, grid.anchor.data(), grid.resolution);
            const StateId next = lattice.neighbour(0, 1, -1);
            ASSERT_NE(next, kNoState);
            for (std::size_t j = 0; j < dimension; ++j)
            {
                double value = grid.anchor[j] - (j == 1 ? lattice.spacing(j) : 0.0);
                if (grid.joints.wraps[j])
                    value = std::remainder(value, 2.0 * M_PI);
                EXPECT_EQ(lattice.target()[j], value) << "dimension " << dimension << ", joint " << j;
            }
        }
    }

    TEST(Lattice, WrappingJointClosesItsTurn)
    {
        JointLattice::Joints joints{{-M_PI}, {M_PI}, {1}, {}};
        const double anchor = 3.0;
        JointLattice lattice;
        lattice.reset(joints, &anchor, 0.3);
        const auto perTurn = std::int32_t(std::ceil(2.0 * M_PI / 0.3 - 1e-9));
        StateId at = 0;
        for (std::int32_t i = 0; i < perTurn; ++i)
            at = lattice.neighbour(at, 0, 1);
        EXPECT_EQ(at, 0u);
        EXPECT_EQ(lattice.size(), std::size_t(perTurn));
        EXPECT_EQ(lattice.neighbour(0, 0, -perTurn), 0u);
    }

    TEST(Lattice, AnchorOutsideItsLimitsStillFindsItsCells)
    {
        // A start below its lower limit (a caller's bad input, caught elsewhere) must not break the lattice.
        JointLattice::Joints joints{{-1.0, -1.0}, {1.0, 1.0}, {0, 0}, {}};
        const double anchor[] = {-1.5, 0.0};
        JointLattice lattice;
        lattice.reset(joints, anchor, 0.1);
        EXPECT_FALSE(lattice.packsCells());
        const StateId up = lattice.neighbour(0, 0, 6);
        ASSERT_NE(up, kNoState);
        const StateId inside = lattice.neighbour(0, 0, 5);
        ASSERT_NE(inside, kNoState);
        EXPECT_EQ(lattice.neighbour(up, 0, -1), inside);
        EXPECT_EQ(lattice.neighbour(inside, 0, -1), kNoState);
        EXPECT_EQ(lattice.neighbour(0, 1, 3), lattice.neighbour(0, 1, 3));
    }
}  // namespace
