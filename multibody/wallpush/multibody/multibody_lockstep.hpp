// wallpush/multibody/multibody_lockstep.hpp: the plain-data interface of the multibody plant's
// lock-step kernel (multibody_lockstep.cpp, compiled for the kernels' instruction set): the
// batch loop of wallpush/detail/lockstep_batch.hpp on Kane's equations (multibody_model.hpp).
#pragma once

#include <cstdint>

#include "wallpush/lockstep_kernel.hpp"
#include "wallpush/multibody/multibody_model.hpp"

namespace wallpush::multibody {

/// kWidth lanes (seeds[kWidth]) to the end or until every lane diverged.
void multibody_batch(const kernel::BatchParams& p, const MultibodyCoefficients<double>& c, const std::uint64_t* seeds,
                     kernel::LaneResult* out);

}  // namespace wallpush::multibody
