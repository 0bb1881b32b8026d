// aperture-stack-runs OUT.exr [--half] [--meta KEY=VALUE]... RUN.pfm...: N independent renders
// of one scene (Mitsuba 3 runs with different seeds, as PFM) become one estimate: the mean
// image and the variance of that mean, sum (x_i - mean)^2 / (N (N - 1)) per pixel-channel,
// written as an EXR the project's comparisons read (R, G, B, variance.R/G/B). The metadata
// aperture:spp is N: the Welch test's degrees of freedom come from the number of estimates
// the variance was taken over, not from the samples inside each.
#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfOutputFile.h>
#include <ImfStringAttribute.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <half.h>

namespace {

struct Pfm {
    int width = 0, height = 0;
    std::vector<float> rgb;  // rows top to bottom
};

// PFM: "PF\nW H\nSCALE\n" (negative scale: little endian), rows bottom to top.
Pfm ReadPfm(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::string magic;
    double scale = 0.0;
    Pfm p;
    if (!(in >> magic >> p.width >> p.height >> scale) || magic != "PF" || p.width <= 0 ||
        p.height <= 0)
        throw std::runtime_error(path + ": not an RGB PFM");
    if (scale > 0.0) throw std::runtime_error(path + ": big-endian PFM not supported");
    in.get();
    std::vector<float> raw(size_t(p.width) * p.height * 3);
    if (!in.read(reinterpret_cast<char*>(raw.data()), std::streamsize(raw.size() * 4)))
        throw std::runtime_error(path + ": truncated");
    p.rgb.resize(raw.size());
    const size_t row = size_t(p.width) * 3;
    for (int y = 0; y < p.height; ++y)
        std::copy_n(raw.begin() + (p.height - 1 - y) * row, row, p.rgb.begin() + y * row);
    return p;
}

template <typename T>
void Write(const std::string& path, int w, int h, const std::vector<float>& mean,
           const std::vector<float>& var, const std::map<std::string, std::string>& meta,
           Imf::PixelType type) {
    Imf::Header header(w, h);
    header.compression() = Imf::ZIP_COMPRESSION;
    const char* names[6] = {"R", "G", "B", "variance.R", "variance.G", "variance.B"};
    for (const char* n : names) header.channels().insert(n, Imf::Channel(type));
    for (const auto& [k, v] : meta) header.insert(k, Imf::StringAttribute(v));
    std::vector<T> m(mean.begin(), mean.end()), v(var.begin(), var.end());
    Imf::FrameBuffer fb;
    for (int c = 0; c < 3; ++c) {
        fb.insert(names[c], Imf::Slice(type, reinterpret_cast<char*>(m.data() + c), 3 * sizeof(T),
                                       size_t(w) * 3 * sizeof(T)));
        fb.insert(names[3 + c], Imf::Slice(type, reinterpret_cast<char*>(v.data() + c),
                                           3 * sizeof(T), size_t(w) * 3 * sizeof(T)));
    }
    Imf::OutputFile file(path.c_str(), header);
    file.setFrameBuffer(fb);
    file.writePixels(h);
}

}  // namespace

int main(int argc, char** argv) {
    std::string out;
    bool half = false;
    std::map<std::string, std::string> meta;
    std::vector<std::string> runs;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--half") {
            half = true;
        } else if (a == "--meta" && i + 1 < argc) {
            const std::string kv = argv[++i];
            const size_t eq = kv.find('=');
            if (eq == std::string::npos) return std::fprintf(stderr, "--meta expects KEY=VALUE\n"), 2;
            meta[kv.substr(0, eq)] = kv.substr(eq + 1);
        } else if (out.empty()) {
            out = a;
        } else {
            runs.push_back(a);
        }
    }
    if (out.empty() || runs.size() < 2) {
        std::fprintf(stderr,
                     "usage: aperture-stack-runs OUT.exr [--half] [--meta K=V]... RUN.pfm RUN.pfm...\n");
        return 2;
    }
    try {
        std::vector<Pfm> images;
        for (const std::string& r : runs) {
            images.push_back(ReadPfm(r));
            if (images.back().width != images[0].width || images.back().height != images[0].height)
                throw std::runtime_error(r + ": size differs from " + runs[0]);
        }
        const size_t n = images[0].rgb.size();
        const double count = double(images.size());
        std::vector<float> mean(n), var(n);
        size_t nonFinite = 0;
        for (size_t i = 0; i < n; ++i) {
            double s = 0.0, s2 = 0.0;
            for (const Pfm& p : images) s += p.rgb[i];
            const double m = s / count;
            for (const Pfm& p : images) s2 += (p.rgb[i] - m) * (p.rgb[i] - m);
            mean[i] = float(m);
            var[i] = float(s2 / (count * (count - 1.0)));
            nonFinite += !std::isfinite(mean[i]);
        }
        if (nonFinite) throw std::runtime_error(std::to_string(nonFinite) + " non-finite values");
        meta["aperture:spp"] = std::to_string(images.size());
        meta["reference:runs"] = std::to_string(images.size());
        if (half)
            Write<::half>(out, images[0].width, images[0].height, mean, var, meta, Imf::HALF);
        else
            Write<float>(out, images[0].width, images[0].height, mean, var, meta, Imf::FLOAT);
        return 0;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "aperture-stack-runs: %s\n", e.what());
        return 1;
    }
}
