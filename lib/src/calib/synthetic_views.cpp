#include "platoon/calib/synthetic_views.hpp"

#include <opencv2/imgproc.hpp>

#include "platoon/render/textured_plane.hpp"

namespace platoon {
namespace {

// Inner corner (c, r) in the board frame: the texture has (W + 3) x (H + 3) squares.
vpColVector corner(const CalibrationTarget& t, int c, int r) {
  vpColVector o(4);
  o[0] = (c + 2 - 0.5 * (t.board.width + 3)) * t.square_m;
  o[1] = (r + 2 - 0.5 * (t.board.height + 3)) * t.square_m;
  o[2] = 0, o[3] = 1;
  return o;
}

}  // namespace

std::vector<vpHomogeneousMatrix> syntheticBoardPoses() {
  const double tilt[][3] = {{0, 0, 0},    {25, 0, 0},     {-25, 0, 0},    {0, 25, 0},     {0, -25, 0},
                            {20, 20, 10}, {-20, 20, -10}, {20, -20, 5},   {-20, -20, -5}, {0, 0, 30},
                            {30, 10, 0},  {-10, 30, 15},  {10, -30, -15}, {15, 15, 45},   {-15, -15, -30}};
  const double off[][3] = {{0, 0, 0.55},        {0.08, 0.05, 0.6}, {-0.08, -0.05, 0.6}, {0.1, -0.07, 0.65},
                           {-0.1, 0.07, 0.65},  {0.12, 0.08, 0.7}, {-0.12, 0.08, 0.7},  {0.12, -0.08, 0.7},
                           {-0.12, -0.08, 0.7}, {0.0, 0.0, 0.5},   {0.05, -0.1, 0.75},  {-0.15, 0.02, 0.7},
                           {0.15, -0.02, 0.7},  {0.0, 0.1, 0.6},   {0.0, -0.1, 0.6}};
  std::vector<vpHomogeneousMatrix> p;
  for (int k = 0; k < 15; ++k)
    p.emplace_back(off[k][0], off[k][1], off[k][2], vpMath::rad(tilt[k][0]), vpMath::rad(tilt[k][1]),
                   vpMath::rad(tilt[k][2]));
  return p;
}

cv::Mat renderChessboardView(const CalibrationTarget& t, const SyntheticCamera& c, const vpHomogeneousMatrix& cMo) {
  const int s = 16;  // texels per square
  const int cols = t.board.width + 3, rows = t.board.height + 3;
  vpImage<unsigned char> tex(static_cast<unsigned>(rows * s), static_cast<unsigned>(cols * s), 255);
  for (int r = 1; r < rows - 1; ++r)
    for (int q = 1; q < cols - 1; ++q)
      if ((r + q) % 2 == 0)
        for (int y = 0; y < s; ++y)
          for (int x = 0; x < s; ++x) tex[static_cast<unsigned>(r * s + y)][static_cast<unsigned>(q * s + x)] = 0;
  vpCameraParameters cam;
  cam.initPersProjWithoutDistortion(c.px, c.py, c.u0, c.v0);
  const unsigned char bg = 110;
  vpImage<unsigned char> I(static_cast<unsigned>(c.size.height), static_cast<unsigned>(c.size.width), bg);
  renderTexturedRect(I, cam, cMo, cols * t.square_m, rows * t.square_m, tex);
  // Distorted pixel (u, v) shows the undistorted ray through it: invert the model by fixed point.
  cv::Mat mapx(c.size, CV_32F), mapy(c.size, CV_32F);
  for (int v = 0; v < c.size.height; ++v)
    for (int u = 0; u < c.size.width; ++u) {
      const double xd = (u - c.u0) / c.px, yd = (v - c.v0) / c.py;
      double x = xd, y = yd;
      for (int k = 0; k < 20; ++k) {
        const double g = 1.0 + c.k1 * (x * x + y * y);
        x = xd / g, y = yd / g;
      }
      mapx.at<float>(v, u) = static_cast<float>(c.u0 + c.px * x);
      mapy.at<float>(v, u) = static_cast<float>(c.v0 + c.py * y);
    }
  const cv::Mat pin(c.size, CV_8UC1, I.bitmap);
  cv::Mat out;
  cv::remap(pin, out, mapx, mapy, cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar(bg));
  return out;
}

cv::Point2d trueCornerPixel(const CalibrationTarget& t, const SyntheticCamera& c, const vpHomogeneousMatrix& cMo,
                            int col, int row) {
  const vpColVector p = cMo * corner(t, col, row);
  const double x = p[0] / p[2], y = p[1] / p[2];
  const double g = 1.0 + c.k1 * (x * x + y * y);
  return {c.u0 + c.px * x * g, c.v0 + c.py * y * g};
}

}  // namespace platoon
