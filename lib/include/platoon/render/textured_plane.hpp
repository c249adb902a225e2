#pragma once
// Draws a textured planar rectangle over an existing 8-bit image (no lighting, no camera response):
// what the calibration views and the plane-geometry tests need. Exact per-sample ray-plane
// intersection, s^2 samples per pixel where the pixel holds a texel edge. vpImageSimulator is not
// used: it drops the last row and column of its region and maps a W-texel texture onto W - 1 texel
// widths, which shifts edges by up to 0.1 px even at 8x supersampling.

#include <visp3/core/vpCameraParameters.h>
#include <visp3/core/vpHomogeneousMatrix.h>
#include <visp3/core/vpImage.h>

namespace platoon {

/// A square of side `size_m` centred on the o frame origin in its x-y plane, texel (0, 0) at
/// o (-size/2, -size/2), seen from the side its o z points away from; s^2 samples per edge pixel.
void renderTexturedSquare(vpImage<unsigned char>& I, const vpCameraParameters& cam, const vpHomogeneousMatrix& cMo,
                          double size_m, const vpImage<unsigned char>& texture, int supersampling = 3);

/// The same for a rectangle width_m x height_m (texture columns along o x, rows along o y).
void renderTexturedRect(vpImage<unsigned char>& I, const vpCameraParameters& cam, const vpHomogeneousMatrix& cMo,
                        double width_m, double height_m, const vpImage<unsigned char>& texture, int supersampling = 3);

}  // namespace platoon
