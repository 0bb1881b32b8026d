#!/usr/bin/env bash
# One device call (repository root; carry .gpu-var packed by ../shared/gpu/pack.sh with the
# aperture builds named in BUILDS and the test binaries named in TESTS, stripped and gzipped
# into .gpu-var/bin): the cheaper solid-angle and sobol estimators of 2026-12-25 against main.
#   1, 2. gpu_sampler_cost_session.sh: samples per second of each build (rates.csv) and time to
#      relMSE 1e-3 with TTE_BUILD (tte.json, tte.txt), here with TTE_REPEAT 2 by default;
#   3. bench/light_sampling_efficiency.sh with TTE_BUILD, 512x512, 1024 spp, two seeds
#      (light_sampling.md; LIGHT_SAMPLING_TABLE=0 leaves it out);
#   4. the test binaries of TESTS with GTEST filters of FILTERS (tests.txt).
# Each step has its own time limit so a slow one cannot take the others' time.
set -uo pipefail
out=${OUT:-out/session}
export OUT=$out BUILDS=${BUILDS:-base final} TTE_BUILD=${TTE_BUILD:-final} TTE_REPEAT=${TTE_REPEAT:-2} \
  TTE_SECONDS=${TTE_SECONDS:-200} \
  TTE_VARIANTS=${TTE_VARIANTS:-independent/mixed independent/solid-angle sobol/mixed sobol/solid-angle}
bash "$(dirname "$0")/gpu_sampler_cost_session.sh"
export APERTURE_CACHE_DIR=$(mktemp -d) PYTHONPATH=$PWD/python
if [[ ${LIGHT_SAMPLING_TABLE:-1} == 1 ]]; then
  timeout 100 bench/light_sampling_efficiency.sh render ".gpu-var/run.sh $TTE_BUILD" /tmp/lse 512x512 1024 2 \
    && bench/light_sampling_efficiency.sh pairs /tmp/lse ".gpu-var/run.sh $TTE_BUILD" | tee "$out/light_sampling.md"
fi
: > "$out/tests.txt"
read -r -a filters <<< "${FILTERS:-}"
i=0
for t in ${TESTS:-}; do
  echo "## $t ${filters[$i]:-*}" >> "$out/tests.txt"
  timeout 120 .gpu-var/run.sh "$t" --gtest_brief=1 --gtest_filter="${filters[$i]:-*}" 2>&1 | tail -15 >> "$out/tests.txt"
  i=$((i + 1))
done
tail -40 "$out/tests.txt"
