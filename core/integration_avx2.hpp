// The kicks on AVX2 (core/integration_avx2.cpp, compiled with -mavx2): the same arithmetic as
// core/integration.cpp, one sphere's x, y and z in one vector. Called only where the CPU has AVX2.
#pragma once

#include "core/integration.hpp"

namespace cascade::avx2 {

bool first_half_kick_and_drift(Particles& particles, SphereRecords& records, const KickSettings& settings,
                               const Vec3* reference, double limit2, SphereForceWork& booked);
void finish_evaluation(Particles& particles, SphereRecords& records, const KickSettings& settings, bool kick,
                       KickGuards& guards);

}  // namespace cascade::avx2
