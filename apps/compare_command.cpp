#include "apps/compare_command.h"

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>

#include "apps/option_table.h"
#include "tracer/io/exr_io.h"
#include "tracer/util/json_writer.h"
#include "validation/image_compare.h"
#include "validation/image_metrics.h"

namespace aperture {

namespace {

using validation::Estimate;

constexpr int kNotApplicable = 3;

struct CompareOptions {
    std::vector<std::string> paths;
    validation::PixelTestOptions test;
    std::string outDir = "compare_output";
    bool assumeExact = false;
    bool json = false;
};

std::vector<Option> CompareTable(CompareOptions& o) {
    std::vector<Option> table;
    Option alpha{.flag = "--alpha",
                 .metavar = "A",
                 .help =
                     "the Welch test's family-wise significance (default 0.01, Sidak\n"
                     "over the pixel channels)"};
    alpha.set = [&o](const std::string& v) {
        char* end = nullptr;
        o.test.alpha = std::strtod(v.c_str(), &end);
        if (v.empty() || *end != '\0' || !(o.test.alpha > 0.0 && o.test.alpha < 1.0))
            throw UsageError("--alpha expects a number in (0, 1), got '" + v + "'");
    };
    table.push_back(alpha);
    table.push_back(TextOption("--out-dir", "DIR", &o.outDir,
                               "where a failing test writes its p-value and error maps\n"
                               "(default ./compare_output)"));
    table.push_back(FlagOption("--assume-exact", &o.assumeExact,
                               "an image without a variance layer is exact (a reference), not\n"
                               "an estimate of unknown error"));
    table.push_back(
        FlagOption("--json", &o.json, "the metrics and the verdict as one JSON object"));
    return table;
}

struct Loaded {
    Estimate estimate;
    std::string noVariance;  // why the per-pixel test cannot use it; empty when it can
};

Loaded Load(const std::string& path, bool assumeExact) {
    ExrImage exr = ReadExr(path);
    Loaded l;
    Estimate& e = l.estimate;
    e.mean = std::move(exr.radiance);
    e.varianceOfMean = std::move(exr.variance);
    std::string varianceNote, sampler = "?";
    bool exact = assumeExact;
    for (const auto& [key, value] : exr.metadata) {
        // The renderer records its sample count; Welch's degrees of freedom need it.
        if (key == "aperture:spp")
            e.samplesPerPixel = std::atof(value.c_str());
        else if (key == "aperture:variance")
            varianceNote = value;
        else if (key == "aperture:sampler")
            sampler = value;
        else if (key == "reference:exact")
            exact = exact || value == "1" || value == "true";
    }
    if (!e.varianceOfMean && !exact) {
        l.noVariance = varianceNote.rfind("omitted", 0) == 0
                           ? path + " has no variance layer (" + sampler +
                                 " sampler): render independent replicas (--seed) and compare "
                                 "their mean (aperture experiment compare A1.exr A2.exr ... B.exr)"
                           : path +
                                 " has no variance layer and does not say it is exact "
                                 "(reference:exact = 1; or --assume-exact): its error is "
                                 "unknown (POV-Ray, one Mitsuba run without replicas)";
    }
    return l;
}

}  // namespace

std::string CompareUsage() {
    CompareOptions unused;
    return "usage: aperture compare A.exr B.exr [options]\n"
           "MSE, RMSE, relMSE, SMAPE and MAPE of A against B, and the per-pixel Welch test where\n"
           "both carry a variance layer (else n/a, with the reason). Exit status: 0 pass, 1 fail,\n"
           "2 bad usage or unreadable input, 3 n/a.\n" +
           FormatOptions(CompareTable(unused));
}

int CompareMain(const std::vector<std::string>& args) {
    if (WantsHelp(args)) {
        std::fputs(CompareUsage().c_str(), stdout);
        return 0;
    }
    CompareOptions o;
    try {
        ParseArguments(CompareTable(o), args, [&o](const std::string& a) {
            if (o.paths.size() == 2)
                throw UsageError("more than two images given ('" + a + "')");
            o.paths.push_back(a);
        });
        if (o.paths.size() != 2)
            throw UsageError("two images are needed: aperture compare A.exr B.exr");
    } catch (const UsageError& e) {
        return ReportUsageError("compare", e);
    }
    try {
        const Loaded la = Load(o.paths[0], o.assumeExact), lb = Load(o.paths[1], o.assumeExact);
        const Estimate &a = la.estimate, &b = lb.estimate;
        if (a.mean.width != b.mean.width || a.mean.height != b.mean.height) {
            std::fprintf(stderr, "aperture: error: %s is %dx%d but %s is %dx%d\n",
                         o.paths[0].c_str(), a.mean.width, a.mean.height, o.paths[1].c_str(),
                         b.mean.width, b.mean.height);
            return 2;
        }
        const validation::ImageMetrics m = validation::ComputeMetrics(a.mean, b.mean);
        std::string notApplicable;
        for (const std::string* why : {&la.noVariance, &lb.noVariance}) {
            if (notApplicable.empty())
                notApplicable = *why;
        }
        validation::PixelTestResult r;
        if (notApplicable.empty())
            r = validation::PixelTest(a, b, o.test);
        const std::string verdict = !notApplicable.empty() ? "n/a" : r.passed ? "pass" : "fail";
        std::string images;
        if (notApplicable.empty() && !r.passed) {
            const std::string name = std::filesystem::path(o.paths[0]).stem().string() + "_vs_" +
                                     std::filesystem::path(o.paths[1]).stem().string();
            images = validation::WriteComparisonImages(o.outDir, name, a, b, r);
        }
        if (o.json) {
            JsonWriter json;
            json.BeginObject();
            json.Field("a", o.paths[0]).Field("b", o.paths[1]);
            json.Field("mse", m.mse).Field("rmse", m.rmse).Field("rel_mse", m.relMse);
            json.Field("smape", m.smape).Field("mape", m.mape);
            json.Field("nonfinite", int64_t(m.nonFinite));
            json.Field("welch", verdict);
            if (!notApplicable.empty())
                json.Field("welch_not_applicable", notApplicable);
            else
                json.Field("welch_pass_fraction", r.passingFraction);
            if (!images.empty())
                json.Field("images", images);
            json.EndObject();
            std::fputs(json.Text().c_str(), stdout);
        } else {
            std::printf(
                "MSE %.6g\nRMSE %.6g\nrelMSE(eps=%.2g) %.6g\nSMAPE(eps=%.2g) %.6g\n"
                "MAPE(eps=%.2g) %.6g\n",
                m.mse, m.rmse, validation::kRelMseEpsilon, m.relMse, validation::kPercentageEpsilon,
                m.smape, validation::kPercentageEpsilon, m.mape);
            if (m.nonFinite > 0)
                std::printf("non-finite pixel-channels: %zu (excluded)\n", m.nonFinite);
            if (!notApplicable.empty())
                std::printf("per-pixel Welch test: n/a: %s\nresult: n/a\n", notApplicable.c_str());
            else
                std::fputs(validation::Describe(r).c_str(), stdout);
            if (!images.empty())
                std::printf("wrote %s\n", images.c_str());
        }
        return verdict == "n/a" ? kNotApplicable : verdict == "pass" ? 0 : 1;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "aperture: error: %s\n", e.what());
        return 2;
    }
}

}  // namespace aperture
