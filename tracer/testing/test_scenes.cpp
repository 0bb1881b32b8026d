#include "tracer/testing/test_scenes.h"

#include <sstream>

namespace aperture::testing {

std::string MaterialBlock(int id, const std::string& rgb, float refl, float refr, float ior,
                          float emittance, float specEx, const std::string& specRgb) {
    std::ostringstream s;
    s << "MATERIAL " << id << "\nRGB " << rgb << "\nSPECEX " << specEx << "\nSPECRGB " << specRgb
      << "\nREFL " << refl << "\nREFR " << refr << "\nREFRIOR " << ior
      << "\nSCATTER 0\nABSCOEFF 0 0 0\nRSCTCOEFF 0\nEMITTANCE " << emittance << "\n\n";
    return s.str();
}

std::string CameraBlock(int res, float fovy, const std::string& eye, const std::string& view,
                        int iterations) {
    std::ostringstream s;
    s << "CAMERA\nRES " << res << " " << res << "\nFOVY " << fovy << "\nITERATIONS " << iterations
      << "\nFILE test.png\nframe 0\nEYE " << eye << "\nVIEW " << view << "\nUP 0 1 0\n\n";
    return s.str();
}

std::string ObjectBlock(int id, const std::string& type, int material, const std::string& trans,
                        const std::string& rotat, const std::string& scale) {
    std::ostringstream s;
    s << "OBJECT " << id << "\n"
      << type << "\nmaterial " << material << "\nframe 0\nTRANS " << trans << "\nROTAT " << rotat
      << "\nSCALE " << scale << "\n\n";
    return s.str();
}

}  // namespace aperture::testing
