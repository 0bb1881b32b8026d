#include "tracer/io/exr_io.h"

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <ImfOutputFile.h>
#include <ImfStringAttribute.h>

#include <array>
#include <exception>
#include <set>
#include <stdexcept>

#include "tracer/io/atomic_file.h"

namespace aperture {

namespace {

constexpr std::array<const char*, 3> kRadianceChannels = {"R", "G", "B"};
constexpr std::array<const char*, 3> kVarianceChannels = {"variance.R", "variance.G", "variance.B"};

// Slices of one interleaved RGB buffer whose first pixel is the data window's corner;
// the strides let OpenEXR read and write our layout directly without a planar copy.
void InsertSlices(Imf::FrameBuffer& fb, const std::array<const char*, 3>& names, const float* base,
                  const Imath::Box2i& dataWindow) {
    const size_t xStride = 3 * sizeof(float);
    const size_t yStride = xStride * static_cast<size_t>(dataWindow.max.x - dataWindow.min.x + 1);
    for (int c = 0; c < 3; ++c)
        fb.insert(names[c], Imf::Slice::Make(Imf::FLOAT, base + c, dataWindow, xStride, yStride));
}

void CheckImage(const std::string& path, const ImageRGB& image, const char* what) {
    if (!image.Consistent() || image.width <= 0 || image.height <= 0)
        throw std::runtime_error(path + ": cannot write EXR: " + what + " is " +
                                 std::to_string(image.width) + "x" + std::to_string(image.height) +
                                 " with " + std::to_string(image.rgb.size()) + " floats");
}

}  // namespace

void WriteExr(const std::string& path, const ImageRGB& radiance, const ImageRGB* varianceOfMean,
              const ExrMetadata& metadata) {
    CheckImage(path, radiance, "radiance");
    if (varianceOfMean) {
        CheckImage(path, *varianceOfMean, "variance");
        if (varianceOfMean->width != radiance.width || varianceOfMean->height != radiance.height)
            throw std::runtime_error(
                path + ": cannot write EXR: variance is " + std::to_string(varianceOfMean->width) +
                "x" + std::to_string(varianceOfMean->height) + ", radiance " +
                std::to_string(radiance.width) + "x" + std::to_string(radiance.height));
    }

    Imf::Header header(radiance.width, radiance.height);
    header.compression() = Imf::ZIP_COMPRESSION;
    for (const char* name : kRadianceChannels)
        header.channels().insert(name, Imf::Channel(Imf::FLOAT));
    if (varianceOfMean)
        for (const char* name : kVarianceChannels)
            header.channels().insert(name, Imf::Channel(Imf::FLOAT));

    std::set<std::string> seen;
    for (const auto& [name, value] : metadata) {
        if (name.empty())
            throw std::runtime_error(path + ": EXR metadata with an empty name");
        if (header.find(name) != header.end())
            throw std::runtime_error(path + ": EXR metadata \"" + name +
                                     "\" clashes with a standard attribute");
        if (!seen.insert(name).second)
            throw std::runtime_error(path + ": EXR metadata \"" + name + "\" given twice");
        header.insert(name, Imf::StringAttribute(value));
    }

    Imf::FrameBuffer fb;
    const Imath::Box2i dataWindow = header.dataWindow();
    InsertSlices(fb, kRadianceChannels, radiance.rgb.data(), dataWindow);
    if (varianceOfMean)
        InsertSlices(fb, kVarianceChannels, varianceOfMean->rgb.data(), dataWindow);

    WriteFileAtomically(path, [&](const std::string& tmp) {
        try {
            // The file is only complete once OutputFile is destroyed (it writes the line
            // offset table then), hence the scope ending before the rename.
            Imf::OutputFile file(tmp.c_str(), header);
            file.setFrameBuffer(fb);
            file.writePixels(radiance.height);
        } catch (const std::exception& e) {
            throw std::runtime_error(path + ": cannot write EXR: " + e.what());
        }
    });
}

ExrImage ReadExr(const std::string& path) {
    try {
        Imf::InputFile file(path.c_str());
        const Imf::Header& header = file.header();
        const Imath::Box2i dw = header.dataWindow();
        const int width = dw.max.x - dw.min.x + 1;
        const int height = dw.max.y - dw.min.y + 1;

        const Imf::ChannelList& channels = header.channels();
        for (const char* name : kRadianceChannels)
            if (!channels.findChannel(name))
                throw std::runtime_error(std::string("no channel ") + name);
        int varianceCount = 0;
        for (const char* name : kVarianceChannels)
            varianceCount += channels.findChannel(name) != nullptr;
        if (varianceCount != 0 && varianceCount != 3)
            throw std::runtime_error("only " + std::to_string(varianceCount) +
                                     " of the 3 variance channels");

        ExrImage out;
        out.radiance = MakeImageRGB(width, height);
        if (varianceCount == 3)
            out.variance = MakeImageRGB(width, height);

        // Files from other tools may have a data window that does not start at (0, 0); the
        // image keeps only the window.
        Imf::FrameBuffer fb;
        InsertSlices(fb, kRadianceChannels, out.radiance.rgb.data(), dw);
        if (out.variance)
            InsertSlices(fb, kVarianceChannels, out.variance->rgb.data(), dw);
        file.setFrameBuffer(fb);
        file.readPixels(dw.min.y, dw.max.y);

        for (auto it = header.begin(); it != header.end(); ++it)
            // By type name rather than dynamic_cast: the executables link libstdc++
            // statically while libOpenEXR uses the shared one, and RTTI across the two is
            // not something to depend on.
            if (std::string(it.attribute().typeName()) == Imf::StringAttribute::staticTypeName())
                out.metadata.emplace_back(
                    it.name(), static_cast<const Imf::StringAttribute&>(it.attribute()).value());
        return out;
    } catch (const std::exception& e) {
        throw std::runtime_error(path + ": cannot read EXR: " + e.what());
    }
}

}  // namespace aperture
