#include "burstar/search/lattice.h"
#include "burstar/search/successor_generator.h"

namespace burstar
{
    void FixedPrimitives::moves(const double *, const JointLattice &lattice, std::vector<Move> &out)
    {
        for (std::uint32_t j = 0; j < lattice.dimension(); ++j)
        {
            out.push_back({j, +1, false});
            out.push_back({j, -1, false});
        }
    }
}  // namespace burstar
