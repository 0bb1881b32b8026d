"""A small synthetic results folder for the bench report tests, every number chosen so that the
expected tables follow by hand: one dated run with render stats, time to error, two Google
Benchmark files and a README, plus an interleaved-rounds file of its own."""
import json
import os

RUN = "gpu_2027-01-01"
DEVICE = "Test GPU"

# samples/s of three renders per kernel: medians 1.1 G and 2.2 G, so baked is 2.00x generic.
THROUGHPUT = {"generic": (1.0e9, 1.2e9, 1.1e9), "baked none": (2.0e9, 2.4e9, 2.2e9)}

# relMSE = 0.8 / spp and seconds = spp / 800 (the wavefront twice as slow): relMSE x seconds is
# 1e-3, so the megakernel reaches 1e-2 at 0.1 s and 1e-3 at 1 s, the wavefront at 0.2 s and 2 s.
SPPS = (8, 64, 512, 4096)


def _bench(name, real_ms, **counters):
    entry = {"name": name + "/manual_time", "run_name": name + "/manual_time", "run_type": "iteration",
             "repetitions": 1, "repetition_index": 0, "threads": 1, "iterations": 10,
             "real_time": real_ms, "cpu_time": real_ms, "time_unit": "ms"}
    entry.update(counters)
    return entry


def megakernel_json():
    """The depth sweep of two kernels (samples/s halves per depth doubling for generic)."""
    benchmarks = []
    for kernel, rate in (("generic", 1.0e9), ("baked", 2.0e9)):
        for depth in (1, 2, 4):
            sps = rate / depth
            benchmarks.append(_bench(f"BM_Megakernel/{kernel}/sample_closed/depth:{depth}", 1e3 / sps * 1e6,
                                     samples_per_second=sps))
    return json.dumps({"context": {"date": "2027-01-01T12:00:00+00:00", "device": DEVICE, "driver": "1.0"},
                       "benchmarks": benchmarks}, indent=2)


def wavefront_json():
    """The megakernel 10 ms, the scan wavefront 25 ms of wall time: 2.50x."""
    return json.dumps({"context": {"date": "2027-01-01T13:00:00+00:00", "device": DEVICE},
                       "benchmarks": [
                           _bench("BM_MegakernelRef/sample_closed/depth:8", 10.0, wall_seconds=0.010,
                                  samples_per_second=1e9),
                           _bench("BM_Wavefront/scan/sample_closed/depth:8", 20.0, wall_seconds=0.025,
                                  samples_per_second=4e8, compaction_share=0.25)]}, indent=2)


def write_results(root):
    """Writes the folder under root; returns the run directory."""
    run = os.path.join(root, RUN)
    os.makedirs(run)
    with open(os.path.join(run, "README.md"), "w") as f:
        f.write("# A synthetic run for the tests (commit 1234abcd)\n")
    with open(os.path.join(run, "log.txt"), "w") as f:
        f.write("not parsed\n")
    with open(os.path.join(run, "throughput.jsonl"), "w") as f:
        for kernel, rates in THROUGHPUT.items():
            for seed, sps in enumerate(rates):
                f.write(json.dumps({"scene": "scenes/box.txt", "width": 64, "height": 64, "max_depth": 8,
                                    "integrator": "path", "kernel_features": kernel, "spp": 16, "seed": seed,
                                    "device": DEVICE, "seconds": 64 * 64 * 16 / sps, "samples_per_second": sps,
                                    "rays_per_sample": 5.0}) + "\n")
    with open(os.path.join(run, "time_error.csv"), "w") as f:
        f.write("variant,spp,seconds,rel_mse\n")
        for variant, slow in (("megakernel-generic", 1.0), ("wavefront-scan", 2.0)):
            for spp in SPPS:
                f.write(f"{variant},{spp},{slow * spp / 800},{0.8 / spp}\n")
    with open(os.path.join(run, "megakernel.json"), "w") as f:
        f.write(megakernel_json())
    with open(os.path.join(run, "wavefront.json"), "w") as f:
        f.write(wavefront_json())
    with open(os.path.join(root, "lavapipe_2027-01-02_pairs.txt"), "w") as f:
        f.write("# three interleaved rounds\n")
        for rnd, (mega, scan) in enumerate(((100e3, 50e3), (120e3, 60e3), (110e3, 55e3)), 1):
            f.write(f"{rnd} mega {mega}\n{rnd} scan {scan}\n")
    return run
