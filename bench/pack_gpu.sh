#!/usr/bin/env bash
# Packs what bench/sessions/gpu_session.sh runs from build folder $1 (default build) into .gpu: the
# binaries stripped and gzipped (the device carry is limited to 64 MiB; the session unpacks).
set -euo pipefail
build=${1:-build}
bins=(aperture validation/aperture-compare
      tracer/render/render_tests tracer/kernels/kernels_tests tracer/render/mesh_tests
      tracer/renderers/megakernel/megakernel_tests tracer/renderers/megakernel/mesh_render_tests
      tracer/renderers/wavefront/wavefront_tests tracer/renderers/multi_device/multi_device_tests
      tracer/renderers/renderer_tests validation/stress/validation_stress_tests
      validation/stress/validation_reintersect_tests validation/validation_render_tests
      validation/validation_glsl_tests bench/aperture_bench bench/aperture_wavefront_bench
      bench/aperture_mesh_bench)
rm -rf .gpu
../shared/gpu/pack.sh .gpu "${bins[@]/#/$build/}" >/dev/null 2>&1
for b in .gpu/bin/*; do strip "$b"; gzip -9 "$b"; done
du -sh .gpu
