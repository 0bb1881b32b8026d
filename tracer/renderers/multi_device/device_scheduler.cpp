#include "tracer/renderers/multi_device/device_scheduler.h"

#include <volk.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <exception>
#include <map>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <thread>

#include "tracer/render/batching.h"
#include "tracer/util/progress.h"
#include "tracer/vk/device_fault.h"

namespace aperture {

namespace {

std::string DeviceListText(const std::vector<vk::DeviceInfo>& devices) {
    std::string list;
    for (const vk::DeviceInfo& d : devices)
        list += "\n  " + d.Describe();
    return list.empty() ? "\n  (none)" : list;
}

struct Chunk {
    int64_t index = 0;  // position in hand-out order (deterministic: in the grid)
    int64_t first = 0;
    int64_t count = 0;
};

// Per-pixel double sums of the merged chunks.
struct Accumulator {
    std::vector<glm::dvec4> sum, sumSq;
    int64_t spp = 0;
    RenderStats stats;

    explicit Accumulator(size_t pixels)
        : sum(pixels, glm::dvec4(0.0)), sumSq(pixels, glm::dvec4(0.0)) {}

    void Add(const FilmSums& film) {
        for (size_t i = 0; i < sum.size(); ++i) {
            sum[i] += glm::dvec4(film.sum[i]);
            sumSq[i] += glm::dvec4(film.sumSq[i]);
        }
        spp += film.spp;
    }

    void Add(const Accumulator& other) {
        for (size_t i = 0; i < sum.size(); ++i) {
            sum[i] += other.sum[i];
            sumSq[i] += other.sumSq[i];
        }
        spp += other.spp;
    }
};

void AddStats(RenderStats& into, const RenderStats& s) {
    into.rays += s.rays;
    // The sum over the devices, not the max: GPU seconds are what the samples cost in device
    // time (samples per GPU second compare one device's throughput across the integrators, and
    // N devices that each work T seconds spend N x T), while how long the devices took side by
    // side is the wall time, stats.seconds. Like rays, it sums over chunks and devices.
    into.gpuSeconds += s.gpuSeconds;
    into.nonFiniteSamples += s.nonFiniteSamples;
    into.batches += s.batches;
    if (into.pathLengthHistogram.size() < s.pathLengthHistogram.size()) {
        into.pathLengthHistogram.resize(s.pathLengthHistogram.size(), 0);
    }
    for (size_t i = 0; i < s.pathLengthHistogram.size(); ++i)
        into.pathLengthHistogram[i] += s.pathLengthHistogram[i];
}

// "device 1 (NAME): ", the prefix of a device's fault message.
std::string DeviceLabel(const vk::DeviceInfo& device) {
    return "device " + std::to_string(device.index) + " (" + device.name + "): ";
}

// The fault of device `context`, its message naming the device.
vk::DeviceFault Labelled(const vk::Context& context, const vk::DeviceFault& fault) {
    return vk::DeviceFault(DeviceLabel(context.Info()) + fault.what(), fault.Result());
}

bool SameModel(const vk::DeviceInfo& a, const vk::DeviceInfo& b) {
    return a.name == b.name && a.driver == b.driver && a.apiVersion == b.apiVersion;
}

// The work queue: hands out chunks of sample indices, merges finished ones, and keeps the
// per-device measurements the dynamic schedule sizes chunks by.
class Scheduler {
public:
    Scheduler(const RenderSettings& s, double chunkSeconds, int64_t chunkSpp, bool deterministic,
              bool staticAssignment, int devices, size_t pixels, const std::atomic<bool>* stop,
              const ProgressFn& progress)
        : total_(s.spp),
          target_(std::max(chunkSeconds, 1e-4)),
          chunkSpp_(chunkSpp),
          deterministic_(deterministic),
          static_(staticAssignment),
          devices_(devices),
          window_(4 * int64_t(devices)),
          stop_(stop),
          progress_(progress),
          start_(NowSeconds()),
          deadline_(s.timeLimit > 0.0 ? start_ + s.timeLimit : 0.0),
          rate_(devices, 0.0),
          lastCount_(devices, 0),
          nextStatic_(devices, 0),
          inFlight_(devices, 0),
          perDevice_(devices),
          pixels_(pixels),
          acc_(pixels) {}

    double Start() const { return start_; }
    double Deadline() const { return deadline_; }

    std::optional<Chunk> Acquire(int d) {
        std::unique_lock lock(mutex_);
        for (;;) {
            if (failed_ || (stop_ && stop_->load()))
                return std::nullopt;
            const double now = NowSeconds();
            if (deadline_ > 0.0 && now >= deadline_)
                return std::nullopt;
            if (deterministic_) {
                const int64_t k = static_ ? d + int64_t(devices_) * nextStatic_[d] : nextGrid_;
                const int64_t first = k * chunkSpp_;
                if (first >= total_)
                    return std::nullopt;
                // Chunks merge in order: a fast device waits rather than piling up films.
                if (k >= mergedChunks_ + window_) {
                    wake_.wait_for(lock, std::chrono::milliseconds(50));
                    continue;
                }
                (static_ ? nextStatic_[d] : nextGrid_)++;
                return Chunk{k, first, std::min(chunkSpp_, total_ - first)};
            }
            if (nextSample_ >= total_)
                return std::nullopt;
            Chunk chunk;
            chunk.index = handedOut_++;
            chunk.first = Take(d, now);
            chunk.count = lastCount_[d];
            return chunk;
        }
    }

    void Complete(int d, const Chunk& chunk, FilmSums film, const RenderStats& stats) {
        {
            std::lock_guard lock(mutex_);
            if (film.spp > 0 && stats.seconds > 0.0)
                rate_[d] = double(film.spp) / stats.seconds;
        }
        {
            std::lock_guard lock(progressMutex_);
            inFlight_[d] = 0;
            completedSpp_ += film.spp;
        }
        if (!deterministic_) {
            // Each device sums into its own accumulator (only thread d touches perDevice_[d]),
            // so no device waits on another's merge.
            if (!perDevice_[d])
                perDevice_[d] = std::make_unique<Accumulator>(pixels_);
            perDevice_[d]->Add(film);
            std::lock_guard lock(mergeMutex_);
            AddStats(acc_.stats, stats);
            return;
        }
        std::lock_guard lock(mergeMutex_);
        AddStats(acc_.stats, stats);
        pending_.emplace(chunk.index, std::move(film));
        int64_t merged = mergedChunks_;  // only this thread (under mergeMutex_) advances it
        for (auto it = pending_.begin(); it != pending_.end() && it->first == merged;
             it = pending_.erase(it)) {
            acc_.Add(it->second);
            ++merged;
        }
        {
            std::lock_guard lock2(mutex_);
            mergedChunks_ = merged;
        }
        wake_.notify_all();
    }

    // The progress of chunks in flight, from the device threads' MegakernelRenderer::Render calls.
    void ChunkProgress(int d, int64_t sppDone) {
        std::lock_guard lock(progressMutex_);
        inFlight_[d] = sppDone;
        if (!progress_)
            return;
        int64_t done = completedSpp_;
        for (int64_t n : inFlight_)
            done += n;
        progress_(done, NowSeconds() - start_);
    }

    void Fail(std::exception_ptr error) {
        {
            std::lock_guard lock(mutex_);
            if (!error_)
                error_ = error;
            failed_ = true;
        }
        wake_.notify_all();
    }

    std::exception_ptr Error() const { return error_; }

    // A device fault (vk::DeviceFault) stops the other devices as an error does, but the
    // chunks merged so far are kept: the first fault's message, and a fault's exception for a
    // render that merged nothing (null when the fault came back as a chunk's checkpoint).
    void Fault(const std::string& message, std::exception_ptr error) {
        {
            std::lock_guard lock(mutex_);
            if (fault_.empty())
                fault_ = message;
            if (!faultError_)
                faultError_ = error;
            failed_ = true;
        }
        wake_.notify_all();
    }

    const std::string& FaultMessage() const { return fault_; }
    std::exception_ptr FaultError() const { return faultError_; }

    // After every thread has finished: whatever is still pending (only after a failure).
    Accumulator& Result() {
        for (auto& [k, film] : pending_)
            acc_.Add(film);
        pending_.clear();
        for (std::unique_ptr<Accumulator>& a : perDevice_) {
            if (a)
                acc_.Add(*a);
            a.reset();
        }
        return acc_;
    }

private:
    // Dynamic schedule: the next range for device d, sized by its measured samples per second
    // to last about target_, at most its rate's share of what is left (so the devices end
    // together), at most 4x its last chunk (a first estimate may be slow: caches, JIT).
    int64_t Take(int d, double now) {
        const int64_t remaining = total_ - nextSample_;
        int64_t n = 1;  // the first chunk measures the device
        if (rate_[d] > 0.0) {
            double sumRate = 0.0;
            for (double r : rate_)
                sumRate += r > 0.0 ? r : rate_[d];  // unmeasured: assume alike
            const double byTime = rate_[d] * target_;
            const double share = std::ceil(double(remaining) * rate_[d] / sumRate);
            double want =
                std::min({byTime, share, 4.0 * double(std::max<int64_t>(lastCount_[d], 1))});
            want =
                std::max(want, byTime / 8.0);  // the tail: no chunks so small that overhead rules
            if (deadline_ > 0.0)
                want = std::min(want, rate_[d] * (deadline_ - now));
            n = std::max<int64_t>(1, int64_t(want));
        }
        n = std::min(n, remaining);
        const int64_t first = nextSample_;
        nextSample_ += n;
        lastCount_[d] = n;
        return first;
    }

    const int64_t total_;
    const double target_;
    const int64_t chunkSpp_;
    const bool deterministic_;
    const bool static_;
    const int devices_;
    const int64_t window_;
    const std::atomic<bool>* stop_;
    const ProgressFn& progress_;
    const double start_;
    const double deadline_;

    std::mutex mutex_;  // the queue and the measurements
    std::condition_variable wake_;
    int64_t nextSample_ = 0;    // dynamic
    int64_t handedOut_ = 0;     // dynamic
    int64_t nextGrid_ = 0;      // deterministic, dynamic pick-up
    int64_t mergedChunks_ = 0;  // deterministic: chunks [0, mergedChunks_) are in the sums
    std::vector<double> rate_;  // samples per pixel per second of GPU time; 0 = not measured
    std::vector<int64_t> lastCount_;
    std::vector<int64_t> nextStatic_;
    bool failed_ = false;
    std::exception_ptr error_;
    std::string fault_;
    std::exception_ptr faultError_;

    std::mutex progressMutex_;
    std::vector<int64_t> inFlight_;
    int64_t completedSpp_ = 0;

    std::vector<std::unique_ptr<Accumulator>> perDevice_;  // dynamic: each device's sums

    std::mutex mergeMutex_;
    std::map<int64_t, FilmSums> pending_;  // deterministic: finished, not yet merged in order
    const size_t pixels_;
    Accumulator acc_;
};

// Runs fn(d) for each context d on its own thread; rethrows the first device's error after
// all have ended (a fault with the device named).
template <typename Fn>
void OnEachDevice(const std::vector<vk::Context*>& contexts, const Fn& fn) {
    const size_t n = contexts.size();
    std::vector<std::exception_ptr> errors(n);
    std::vector<std::thread> threads;
    for (size_t d = 0; d < n; ++d) {
        threads.emplace_back([&, d] {
            try {
                fn(d);
            } catch (const vk::DeviceFault& fault) {
                errors[d] = std::make_exception_ptr(Labelled(*contexts[d], fault));
            } catch (...) {
                errors[d] = std::current_exception();
            }
        });
    }
    for (std::thread& t : threads)
        t.join();
    for (const std::exception_ptr& e : errors) {
        if (e)
            std::rethrow_exception(e);
    }
}

}  // namespace

std::vector<uint32_t> ResolveDeviceList(const std::string& spec,
                                        const std::vector<vk::DeviceInfo>& devices) {
    if (devices.empty()) {
        throw std::runtime_error(
            "--devices " + spec +
            ": no Vulkan device found (for the CPU: apt-get install mesa-vulkan-drivers)");
    }
    std::vector<uint32_t> indices;
    if (spec == "all") {
        for (const vk::DeviceInfo& d : devices) {
            if (d.type != VK_PHYSICAL_DEVICE_TYPE_CPU)
                indices.push_back(d.index);
        }
        if (indices.empty()) {
            for (const vk::DeviceInfo& d : devices)
                indices.push_back(d.index);
        }
        return indices;
    }
    size_t begin = 0;
    for (;;) {
        const size_t comma = spec.find(',', begin);
        const std::string entry =
            spec.substr(begin, comma == std::string::npos ? std::string::npos : comma - begin);
        const bool digits = !entry.empty() && entry.size() <= 9 &&
                            std::all_of(entry.begin(), entry.end(),
                                        [](unsigned char c) { return std::isdigit(c); });
        if (!digits) {
            throw std::runtime_error(
                "--devices expects 'all' or comma-separated device indices such as 0,1; '" + entry +
                "' in '" + spec + "' is not an index");
        }
        const unsigned long index = std::stoul(entry);
        if (index >= devices.size()) {
            throw std::runtime_error("--devices: device index " + entry + " is out of range; " +
                                     std::to_string(devices.size()) +
                                     " device(s):" + DeviceListText(devices));
        }
        indices.push_back(uint32_t(index));
        if (comma == std::string::npos)
            break;
        begin = comma + 1;
    }
    return indices;
}

std::vector<std::unique_ptr<vk::Context>> CreateDeviceContexts(const std::vector<uint32_t>& indices,
                                                               bool validation) {
    std::vector<std::unique_ptr<vk::Context>> contexts;
    for (uint32_t index : indices) {
        contexts.push_back(
            vk::Context::Create({.device = std::to_string(index), .validation = validation}));
    }
    // Context::Create leaves volk's device-level pointers on the last device's driver
    // (volkLoadDevice); through the loader's trampolines every device is reached correctly.
    if (contexts.size() > 1)
        volkLoadInstance(volkGetLoadedInstance());
    return contexts;
}

int64_t DefaultChunkSpp(int64_t spp) {
    return std::max<int64_t>(1, (spp + 31) / 32);
}

DeviceScheduler::DeviceScheduler(const std::vector<vk::Context*>& contexts,
                                 const GpuSceneData& scene, const RendererMaker& make,
                                 const MultiDeviceSettings& multi)
    : contexts_(contexts), renderers_(contexts.size()), multi_(multi) {
    if (contexts.empty())
        throw std::invalid_argument("DeviceScheduler needs at least one device");
    OnEachDevice(contexts, [&](size_t d) { renderers_[d] = make(*contexts[d], scene); });
}

DeviceScheduler::~DeviceScheduler() = default;

MultiDeviceResult DeviceScheduler::Schedule(const RenderSettings& settings,
                                            const MultiDeviceSettings& multi,
                                            const CameraBasis& camera, const ProgressFn& progress,
                                            const std::atomic<bool>* stop) {
    // Each chunk would run its own pilot and counts (the CLI refuses --adaptive --devices).
    if (settings.adaptive) {
        throw std::invalid_argument(
            "adaptive sampling needs the whole image on one device: its counts come from one "
            "pilot of every pixel");
    }
    const int n = int(renderers_.size());
    const size_t pixels = size_t(settings.width) * size_t(settings.height);
    bool sameModel = true;
    for (vk::Context* c : contexts_)
        sameModel = sameModel && SameModel(c->Info(), contexts_[0]->Info());
    const int64_t chunkSpp =
        multi.deterministic ? (multi.chunkSpp > 0 ? multi.chunkSpp : DefaultChunkSpp(settings.spp))
                            : 0;
    const bool staticAssignment = multi.deterministic && (multi.staticAssignment || !sameModel);
    // A tracer builds its pipeline on its first render: a render of 0 samples builds them all
    // in parallel before the clock starts, so seconds and throughput exclude compilation, as
    // a one-device render's do.
    OnEachDevice(contexts_, [&](size_t d) {
        RenderSettings warm = settings;
        warm.spp = 0;
        warm.timeLimit = 0.0;
        renderers_[d]->Render(warm, camera, {}, nullptr, nullptr);
    });
    const double chunkSeconds =
        multi.chunkSeconds > 0.0 ? multi.chunkSeconds : 4.0 * settings.targetBatchSeconds;
    Scheduler scheduler(settings, chunkSeconds, chunkSpp, multi.deterministic, staticAssignment, n,
                        pixels, stop, progress);

    std::vector<DeviceShare> shares(n);
    std::vector<std::thread> threads;
    for (int d = 0; d < n; ++d) {
        shares[d].index = contexts_[d]->Info().index;
        shares[d].name = contexts_[d]->Info().name;
        threads.emplace_back([&, d] {
            try {
                while (const std::optional<Chunk> chunk = scheduler.Acquire(d)) {
                    RenderSettings s = settings;
                    s.firstSample = chunk->first;
                    s.spp = chunk->count;
                    s.timeLimit = 0.0;
                    if (scheduler.Deadline() > 0.0)
                        s.timeLimit = std::max(scheduler.Deadline() - NowSeconds(), 1e-6);
                    RenderStats stats;
                    const double t0 = NowSeconds();
                    FilmSums film = renderers_[d]->Render(
                        s, camera, [&](int64_t done, double) { scheduler.ChunkProgress(d, done); },
                        stop, &stats);
                    shares[d].seconds += NowSeconds() - t0;
                    shares[d].spp += film.spp;
                    shares[d].chunks++;
                    shares[d].rays += stats.rays;
                    scheduler.Complete(d, *chunk, std::move(film), stats);
                    if (!stats.deviceFault.empty()) {  // that film was the chunk's checkpoint
                        scheduler.Fault(DeviceLabel(contexts_[d]->Info()) + stats.deviceFault,
                                        nullptr);
                        break;
                    }
                }
            } catch (const vk::DeviceFault& fault) {
                const vk::DeviceFault labelled = Labelled(*contexts_[d], fault);
                scheduler.Fault(labelled.what(), std::make_exception_ptr(labelled));
            } catch (...) {
                scheduler.Fail(std::current_exception());
            }
        });
    }
    for (std::thread& t : threads)
        t.join();
    if (scheduler.Error())
        std::rethrow_exception(scheduler.Error());
    const double seconds = NowSeconds() - scheduler.Start();

    Accumulator& acc = scheduler.Result();
    if (acc.spp == 0 && scheduler.FaultError())
        std::rethrow_exception(scheduler.FaultError());  // a fault before any sample was merged
    MultiDeviceResult r;
    r.film.width = settings.width;
    r.film.height = settings.height;
    r.film.spp = acc.spp;
    r.film.sum.resize(pixels);
    r.film.sumSq.resize(pixels);
    for (size_t i = 0; i < pixels; ++i) {
        r.film.sum[i] = glm::vec4(acc.sum[i]);
        r.film.sumSq[i] = glm::vec4(acc.sumSq[i]);
    }
    r.stats = acc.stats;
    r.stats.seconds = seconds;
    r.stats.deviceFault = scheduler.FaultMessage();
    for (DeviceShare& s : shares) {
        s.samplesPerSecond = s.seconds > 0.0 ? double(s.spp) * double(pixels) / s.seconds : 0.0;
    }
    r.devices = std::move(shares);
    r.schedule = !multi.deterministic ? "dynamic"
                 : staticAssignment   ? "deterministic-static"
                                      : "deterministic";
    r.chunkSpp = chunkSpp;
    return r;
}

FilmSums DeviceScheduler::Render(const RenderSettings& settings, const CameraBasis& camera,
                                 const ProgressFn& progress, const std::atomic<bool>* stop,
                                 RenderStats* stats) {
    MultiDeviceResult result = Schedule(settings, multi_, camera, progress, stop);
    if (stats)
        *stats = result.stats;
    last_ = {.devices = std::move(result.devices),
             .schedule = result.schedule,
             .chunkSpp = result.chunkSpp};
    return std::move(result.film);
}

RenderReport DeviceScheduler::Report(const RenderSettings& settings, const CameraBasis& camera,
                                     const RenderStats& stats) const {
    RenderReport report = renderers_[0]->Report(settings, camera, stats);
    report.devices = last_.devices;
    report.schedule = last_.schedule;
    report.chunkSpp = last_.chunkSpp;
    int64_t total = 0;
    for (const DeviceShare& d : report.devices)
        total += d.spp;
    for (const DeviceShare& d : report.devices) {
        char line[256];
        std::snprintf(line, sizeof line,
                      "device %u (%s): %lld spp (%.1f%%) in %d chunk(s), %.2f s, %s", d.index,
                      d.name.c_str(), (long long)d.spp,
                      total > 0 ? 100.0 * double(d.spp) / double(total) : 0.0, d.chunks, d.seconds,
                      FormatSampleRate(d.samplesPerSecond).c_str());
        report.notes.push_back(line);
    }
    return report;
}

}  // namespace aperture
