// BM_CeilingRatio (ceiling_bench.cpp): Aperture beside the hard-coded ceiling kernel.
#pragma once

namespace aperture::bench {

/// Registers BM_CeilingRatio/{sample_closed,ceiling_cornell}/depth:8.
void RegisterCeilingBenchmarks();

}  // namespace aperture::bench
