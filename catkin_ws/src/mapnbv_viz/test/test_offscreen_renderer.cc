// Pixel-level tests of the OSMesa renderer: known scenes, colours checked where project() says
// things land.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <random>
#include <unistd.h>

#include <opencv2/imgcodecs.hpp>

#include "mapnbv_viz/colours.h"
#include "mapnbv_viz/image_io.h"
#include "mapnbv_viz/offscreen_renderer.h"

using namespace mapnbv;
using namespace mapnbv::viz;

namespace {

const Rgb kRed{1.f, 0.f, 0.f}, kGreen{0.f, 1.f, 0.f}, kBlue{0.f, 0.f, 1.f};

PointCloud denseCube(const Eigen::Vector3f& centre, float half, float step) {
  PointCloud pts;
  for (float x = -half; x <= half + 1e-6f; x += step)
    for (float y = -half; y <= half + 1e-6f; y += step)
      for (float z = -half; z <= half + 1e-6f; z += step) pts.push_back(centre + Eigen::Vector3f(x, y, z));
  return pts;
}

RenderCamera fromPlusX(int w = 160, int h = 120) {
  RenderCamera cam;
  cam.eye = Eigen::Vector3d(5, 0, 0);
  cam.target = Eigen::Vector3d::Zero();
  cam.width = w;
  cam.height = h;
  return cam;
}

cv::Vec3b pixelAt(const cv::Mat& img, const ProjectedPoint& p) {
  EXPECT_TRUE(p.in_image);
  return img.at<cv::Vec3b>(p.row(), p.col());
}

// BGR pixel close to an Rgb colour.
::testing::AssertionResult near(const cv::Vec3b& px, const Rgb& c, int tol = 8) {
  const cv::Vec3b want = c.bgrBytes();
  for (int i = 0; i < 3; ++i)
    if (std::abs(int(px[i]) - int(want[i])) > tol)
      return ::testing::AssertionFailure() << "pixel BGR (" << int(px[0]) << "," << int(px[1]) << "," << int(px[2])
                                           << ") != expected (" << int(want[0]) << "," << int(want[1]) << ","
                                           << int(want[2]) << ")";
  return ::testing::AssertionSuccess();
}

bool isRedish(const cv::Vec3b& px) { return px[2] > 200 && px[1] < 60 && px[0] < 60; }

}  // namespace

TEST(OffscreenRenderer, RedCubeSeenFromPlusXLandsAtProjectedOriginCornersStayBackground) {
  OffscreenRenderer r(fromPlusX());
  r.clear(colours::kWhite);
  r.drawPoints(denseCube({0, 0, 0}, 0.3f, 0.03f), kRed, 3.f);
  const cv::Mat img = r.image();
  ASSERT_EQ(img.type(), CV_8UC3);
  ASSERT_EQ(img.cols, 160);
  ASSERT_EQ(img.rows, 120);
  const ProjectedPoint o = r.projectPoint(Eigen::Vector3d::Zero());
  EXPECT_NEAR(o.pixel.x(), 80.0, 1e-9);  // the target is the image centre
  EXPECT_NEAR(o.pixel.y(), 60.0, 1e-9);
  EXPECT_TRUE(isRedish(pixelAt(img, o)));
  for (const cv::Point c : {cv::Point(0, 0), cv::Point(159, 0), cv::Point(0, 119), cv::Point(159, 119)})
    EXPECT_TRUE(near(img.at<cv::Vec3b>(c), colours::kWhite, 0)) << "corner " << c;
  // The cube's projected size matches the pinhole model: half-width 0.3 at distance 4.7..5.3.
  const Eigen::Vector2d edge = r.project(Eigen::Vector3d(0.3, 0.0, 0.0));  // front face centre
  EXPECT_NEAR(edge.x(), 80.0, 1e-9);
  const double f = 60.0 / std::tan(20.0 * M_PI / 180.0);  // focal length in pixels (vertical fov 40)
  EXPECT_NEAR(r.project(Eigen::Vector3d(0.3, 0.3, 0.0)).x(), 80.0 + f * 0.3 / 4.7, 1e-6);
}

TEST(OffscreenRenderer, PlusYIsRightOfImageSeenFromPlusXAndPlusZIsUp) {
  OffscreenRenderer r(fromPlusX());
  r.clear();
  r.drawPoints(denseCube({0, 0, 0}, 0.2f, 0.02f), kRed, 3.f);
  r.drawPoints(denseCube({0, 1.0f, 0}, 0.2f, 0.02f), kGreen, 3.f);
  r.drawPoints(denseCube({0, 0, 1.0f}, 0.2f, 0.02f), kBlue, 3.f);
  const cv::Mat img = r.image();
  const ProjectedPoint red = r.projectPoint({0, 0, 0}), green = r.projectPoint({0, 1, 0}), blue = r.projectPoint({0, 0, 1});
  EXPECT_GT(green.pixel.x(), red.pixel.x() + 20);  // +y right
  EXPECT_NEAR(green.pixel.y(), red.pixel.y(), 1e-9);
  EXPECT_LT(blue.pixel.y(), red.pixel.y() - 20);  // +z up (rows grow down)
  EXPECT_TRUE(near(pixelAt(img, green), kGreen));
  EXPECT_TRUE(near(pixelAt(img, blue), kBlue));
  EXPECT_TRUE(near(pixelAt(img, red), kRed));
  // Mirror position (-y, left of the image) stays background.
  const ProjectedPoint left = r.projectPoint({0, -1, 0});
  EXPECT_LT(left.pixel.x(), red.pixel.x() - 20);
  EXPECT_TRUE(near(pixelAt(img, left), colours::kWhite, 0));
}

TEST(OffscreenRenderer, DepthTestNearerCloudHidesFartherOneWhateverTheDrawOrder) {
  for (const bool blue_first : {true, false}) {
    OffscreenRenderer r(fromPlusX());
    r.clear();
    const PointCloud red = denseCube({0, 0, 0}, 0.3f, 0.03f), blue = denseCube({1.5f, 0, 0}, 0.1f, 0.01f);
    if (blue_first) {
      r.drawPoints(blue, kBlue, 3.f);
      r.drawPoints(red, kRed, 3.f);
    } else {
      r.drawPoints(red, kRed, 3.f);
      r.drawPoints(blue, kBlue, 3.f);
    }
    const cv::Mat img = r.image();
    const ProjectedPoint b = r.projectPoint({1.5, 0, 0}), o = r.projectPoint({0, 0, 0});
    EXPECT_EQ(b.col(), o.col());  // same pixel: they overlap
    EXPECT_EQ(b.row(), o.row());
    EXPECT_LT(b.depth, o.depth);
    EXPECT_TRUE(near(pixelAt(img, b), kBlue)) << "blue_first=" << blue_first;
    // Off the small blue cube, the red one shows.
    EXPECT_TRUE(isRedish(pixelAt(img, r.projectPoint({0, 0.25, 0.25}))));
  }
}

TEST(OffscreenRenderer, WriteDepthFalseDoesNotOccludeLaterDrawing) {
  OffscreenRenderer r(fromPlusX());
  r.clear();
  r.drawPoints(denseCube({1.5f, 0, 0}, 0.1f, 0.01f), kBlue, 3.f, /*write_depth=*/false);  // nearer backdrop
  r.drawPoints(denseCube({0, 0, 0}, 0.3f, 0.03f), kRed, 3.f);
  EXPECT_TRUE(isRedish(pixelAt(r.image(), r.projectPoint({1.5, 0, 0}))));
}

TEST(OffscreenRenderer, LineStripAndArrowDrawTheirColourAlongTheProjectedSegment) {
  RenderCamera cam = fromPlusX(200, 150);
  OffscreenRenderer r(cam);
  r.clear();
  const Eigen::Vector3d a(0, -1, -0.5), b(0, 1, -0.5);
  r.drawLineStrip({a, b}, kRed, 3.f);
  const Eigen::Vector3d o(0, -1, 0.5), d(0, 1, 0);
  r.drawArrow(o, d, 2.0, kGreen, 3.f, 0.3);
  r.drawLineStrip({Eigen::Vector3d(0, -1, 0), Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0, 0, 0.3)}, kBlue, 3.f);
  const cv::Mat img = r.image();
  for (const double t : {0.1, 0.25, 0.5, 0.75, 0.9}) {
    EXPECT_TRUE(near(pixelAt(img, r.projectPoint(a + t * (b - a))), kRed)) << "line t=" << t;
    EXPECT_TRUE(near(pixelAt(img, r.projectPoint(o + t * 2.0 * d)), kGreen)) << "arrow t=" << t;
  }
  // The head is wider than the shaft: off-axis near its base is green, and beyond the tip is not.
  const Eigen::Vector3d head_side = o + 1.45 * d + Eigen::Vector3d(0, 0, 0.12);
  EXPECT_TRUE(near(pixelAt(img, r.projectPoint(head_side)), kGreen));
  EXPECT_TRUE(near(pixelAt(img, r.projectPoint(o + 2.15 * d)), colours::kWhite, 0));
  const Eigen::Vector3d shaft_side = o + 0.5 * d + Eigen::Vector3d(0, 0, 0.12);
  EXPECT_TRUE(near(pixelAt(img, r.projectPoint(shaft_side)), colours::kWhite, 0));
  EXPECT_TRUE(near(pixelAt(img, r.projectPoint({0, -0.5, 0})), kBlue));
  EXPECT_TRUE(near(pixelAt(img, r.projectPoint({0, 0, 0.15})), kBlue));
  // Dashed lines leave gaps.
  r.clear();
  r.drawLineStrip({a, b}, kRed, 2.f, /*dashed=*/true);
  const cv::Mat dashed = r.image();
  int on = 0, off = 0;
  for (int i = 1; i < 40; ++i) {
    const cv::Vec3b px = pixelAt(dashed, r.projectPoint(a + (i / 40.0) * (b - a)));
    (near(px, kRed) ? on : off) += 1;
  }
  EXPECT_GT(on, 5);
  EXPECT_GT(off, 5);
}

TEST(OffscreenRenderer, TopViewShowsXRightYUpConsistentWithProject) {
  const Eigen::AlignedBox3d box(Eigen::Vector3d(-1, -1, 0), Eigen::Vector3d(1, 1, 1));
  const RenderCamera cam = fitCamera(ViewKind::kTop, box, 200, 150);
  EXPECT_TRUE(cam.orthographic);
  OffscreenRenderer r(cam);
  r.clear();
  r.drawPoints(denseCube({0.8f, 0, 0.5f}, 0.08f, 0.01f), kRed, 3.f);
  r.drawPoints(denseCube({-0.8f, 0, 0.5f}, 0.08f, 0.01f), kBlue, 3.f);
  r.drawPoints(denseCube({0, 0.8f, 0.5f}, 0.08f, 0.01f), kGreen, 3.f);
  const cv::Mat img = r.image();
  const ProjectedPoint px = r.projectPoint({0.8, 0, 0.5}), nx = r.projectPoint({-0.8, 0, 0.5}),
                       py = r.projectPoint({0, 0.8, 0.5}), ny = r.projectPoint({0, -0.8, 0.5});
  EXPECT_GT(px.pixel.x(), nx.pixel.x() + 50);  // +x to the right
  EXPECT_LT(py.pixel.y(), ny.pixel.y() - 50);  // +y up
  EXPECT_TRUE(near(pixelAt(img, px), kRed));
  EXPECT_TRUE(near(pixelAt(img, nx), kBlue));
  EXPECT_TRUE(near(pixelAt(img, py), kGreen));
  EXPECT_TRUE(near(pixelAt(img, ny), colours::kWhite, 0));
  // Orthographic: height does not move a point.
  EXPECT_NEAR((r.project({0.8, 0, 0}) - r.project({0.8, 0, 1})).norm(), 0.0, 1e-9);
}

TEST(OffscreenRenderer, FitCameraKeepsBoxAndExtraPointsInFrame) {
  const Eigen::AlignedBox3d box(Eigen::Vector3d(-2, -1, 0), Eigen::Vector3d(2, 1, 1.5));
  const std::vector<Eigen::Vector3d> extra = {{5, 0, 1}, {0, -4, 2}, {-3, 3, 0.5}};
  for (const ViewKind v : {ViewKind::kIso, ViewKind::kFront, ViewKind::kSide, ViewKind::kTop}) {
    const RenderCamera cam = fitCamera(v, box, 320, 240, extra);
    OffscreenRenderer r(cam);
    std::vector<Eigen::Vector3d> pts = extra;
    for (int i = 0; i < 8; ++i) pts.push_back(box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(i)));
    double min_margin = 1e9;
    for (const auto& p : pts) {
      const ProjectedPoint q = r.projectPoint(p);
      EXPECT_TRUE(q.in_image) << viewKindName(v) << " point " << p.transpose();
      min_margin = std::min({min_margin, q.pixel.x(), 320 - q.pixel.x(), q.pixel.y(), 240 - q.pixel.y()});
    }
    EXPECT_GT(min_margin, 3.0) << viewKindName(v);
    EXPECT_LT(min_margin, 40.0) << viewKindName(v) << ": fits tightly, not tiny";
  }
  // The named views look from where the conventions say.
  const RenderCamera iso = fitCamera(ViewKind::kIso, box, 320, 240);
  const Eigen::Vector3d w = (iso.eye - iso.target).normalized();
  EXPECT_NEAR(std::atan2(w.y(), w.x()) * 180 / M_PI, -45.0, 1e-9);
  EXPECT_NEAR(std::asin(w.z()) * 180 / M_PI, 30.0, 1e-9);
  EXPECT_GT(fitCamera(ViewKind::kSide, box, 320, 240).eye.x(), 2.0);
  EXPECT_LT(fitCamera(ViewKind::kFront, box, 320, 240).eye.y(), -1.0);
  EXPECT_EQ(parseViewKind("top"), ViewKind::kTop);
  EXPECT_THROW(parseViewKind("diagonal"), std::invalid_argument);
}

TEST(OffscreenRenderer, PerPointColoursGridAndFrustum) {
  OffscreenRenderer r(fromPlusX());
  r.clear(colours::kBlack);
  PointCloud pts = {{0, -0.5f, 0}, {0, 0.5f, 0}};
  r.drawPoints(pts, std::vector<Rgb>{kRed, kGreen}, 5.f);
  EXPECT_THROW(r.drawPoints(pts, std::vector<Rgb>{kRed}, 5.f), std::invalid_argument);
  cv::Mat img = r.image();
  EXPECT_TRUE(near(pixelAt(img, r.projectPoint({0, -0.5, 0})), kRed));
  EXPECT_TRUE(near(pixelAt(img, r.projectPoint({0, 0.5, 0})), kGreen));
  EXPECT_TRUE(near(img.at<cv::Vec3b>(0, 0), colours::kBlack, 0));

  RenderCamera cam;  // looking down at the grid from an angle
  cam.eye = Eigen::Vector3d(4, -4, 3);
  cam.width = 200;
  cam.height = 150;
  r.setCamera(cam);  // resizes the buffer
  r.clear();
  r.drawGroundGrid(0.0, 1.0, 0.5, kBlue, Eigen::Vector2d::Zero(), 2.f);
  img = r.image();
  ASSERT_EQ(img.cols, 200);
  EXPECT_TRUE(near(pixelAt(img, r.projectPoint({0.5, 0.25, 0})), kBlue));  // on the line x = 0.5
  EXPECT_TRUE(near(pixelAt(img, r.projectPoint({0.25, 0.25, 0})), colours::kWhite, 0));  // cell centre
  r.clear();
  r.drawCameraFrustum({0, 0, 0}, {1, 0, 0}, 60, 45, 1.0, kRed, 2.f);
  img = r.image();
  const Eigen::Vector3d corner(1.0, std::tan(M_PI / 6), std::tan(22.5 * M_PI / 180));
  EXPECT_TRUE(near(pixelAt(img, r.projectPoint(0.5 * corner)), kRed));  // on an edge from the apex
}

TEST(OffscreenRenderer, SeveralRenderersInOneProcess) {
  {
    OffscreenRenderer a(fromPlusX(64, 48));
    a.clear(kRed);
    EXPECT_TRUE(near(a.image().at<cv::Vec3b>(10, 10), kRed, 0));
  }
  OffscreenRenderer b(fromPlusX(80, 40));
  b.clear(kGreen);
  EXPECT_EQ(b.image().cols, 80);
  // Two alive at once, interleaved: each keeps its own buffer.
  OffscreenRenderer c(fromPlusX(32, 32));
  c.clear(kBlue);
  b.drawPoints(denseCube({0, 0, 0}, 0.3f, 0.03f), kRed, 3.f);
  EXPECT_TRUE(near(c.image().at<cv::Vec3b>(16, 16), kBlue, 0));
  const cv::Mat bi = b.image();
  EXPECT_TRUE(near(bi.at<cv::Vec3b>(0, 0), kGreen, 0));
  EXPECT_TRUE(isRedish(pixelAt(bi, b.projectPoint({0, 0, 0}))));
  for (int i = 0; i < 5; ++i) {
    OffscreenRenderer d(fromPlusX(50 + i, 30));
    d.clear(kBlue);
    EXPECT_TRUE(near(d.image().at<cv::Vec3b>(5, 5), kBlue, 0));
  }
}

TEST(OffscreenRenderer, RejectsDegenerateCameras) {
  RenderCamera cam;
  cam.eye = cam.target;
  EXPECT_THROW(OffscreenRenderer{cam}, std::invalid_argument);
  cam = RenderCamera();
  cam.eye = Eigen::Vector3d(0, 0, 5);  // up parallel to the view direction
  EXPECT_THROW(OffscreenRenderer{cam}, std::invalid_argument);
  cam = RenderCamera();
  cam.width = 0;
  EXPECT_THROW(OffscreenRenderer{cam}, std::invalid_argument);
}

TEST(OffscreenRenderer, PngWrittenAndReadBackWithTheSameSizeAndPixels) {
  OffscreenRenderer r(fromPlusX(123, 77));
  r.clear();
  r.drawPoints(denseCube({0, 0, 0}, 0.3f, 0.03f), kRed, 3.f);
  const cv::Mat img = r.image();
  const std::string path =
      (std::filesystem::temp_directory_path() / ("mapnbv_viz_png_" + std::to_string(::getpid()) + ".png")).string();
  writePng(path, img);
  const cv::Mat back = cv::imread(path, cv::IMREAD_COLOR);
  std::filesystem::remove(path);
  ASSERT_FALSE(back.empty());
  EXPECT_EQ(back.cols, 123);
  EXPECT_EQ(back.rows, 77);
  EXPECT_EQ(cv::norm(back, img, cv::NORM_INF), 0.0);
  EXPECT_THROW(writePng("/nonexistent_dir_mapnbv_viz/x.png", img), std::runtime_error);
  EXPECT_THROW(writePng(path, cv::Mat()), std::runtime_error);
}

TEST(Colours, PaletteAndGainMap) {
  for (int i = 0; i < robotPaletteSize(); ++i)
    for (int j = i + 1; j < robotPaletteSize(); ++j) {
      const Rgb a = robotColour(i), b = robotColour(j);
      EXPECT_GT(std::abs(a.r - b.r) + std::abs(a.g - b.g) + std::abs(a.b - b.b), 0.2f) << i << " vs " << j;
    }
  EXPECT_TRUE(near(robotColour(0).bgrBytes(), Rgb::fromHex(0x0072B2), 0));  // Okabe-Ito blue
  EXPECT_TRUE(near(robotColour(robotPaletteSize()).bgrBytes(), robotColour(0), 0));  // wraps
  EXPECT_TRUE(near(viridis(0.0).bgrBytes(), Rgb::fromHex(0x440154), 0));
  EXPECT_TRUE(near(viridis(1.0).bgrBytes(), Rgb::fromHex(0xFDE725), 0));
  EXPECT_TRUE(near(viridis(2.0).bgrBytes(), Rgb::fromHex(0xFDE725), 0));
  EXPECT_TRUE(near(gainColour(5, 10, 1).bgrBytes(), viridis(0.5), 0));
  EXPECT_TRUE(near(gainColour(5, 10, 0).bgrBytes(), colours::kInfeasible, 0));
  EXPECT_TRUE(near(gainColour(5, 10, -1).bgrBytes(), viridis(0.5), 0));  // not planned keeps its gain colour
  const Rgb g = colours::kInfeasible;
  EXPECT_FLOAT_EQ(g.r, g.g);  // grey
  EXPECT_FLOAT_EQ(g.g, g.b);
}

TEST(OffscreenRenderer, TimingFiftyThousandPoints800x600) {
  std::mt19937 rng(7);
  std::normal_distribution<float> n(0.f, 0.5f);
  PointCloud pts(50000);
  std::vector<Rgb> cols(pts.size());
  for (std::size_t i = 0; i < pts.size(); ++i) {
    pts[i] = Eigen::Vector3f(n(rng), n(rng), n(rng) + 0.5f);
    cols[i] = robotColour(static_cast<int>(i % 3));
  }
  const Eigen::AlignedBox3d box(Eigen::Vector3d(-1.5, -1.5, -1), Eigen::Vector3d(1.5, 1.5, 2));
  OffscreenRenderer r(fitCamera(ViewKind::kIso, box, 800, 600));
  const int reps = 3;
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < reps; ++i) {
    r.clear();
    r.drawPoints(pts, cols, 2.f);
    const cv::Mat img = r.image();
    ASSERT_EQ(img.cols, 800);
  }
  const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count() / reps;
  const std::string path =
      (std::filesystem::temp_directory_path() / ("mapnbv_viz_timing_" + std::to_string(::getpid()) + ".png")).string();
  const cv::Mat img = r.image();
  const auto t1 = std::chrono::steady_clock::now();
  writePng(path, img);
  const double png_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t1).count();
  std::filesystem::remove(path);
  std::cout << "[ timing ] " << r.glInfo() << "\n[ timing ] 800x600, 50000 points (per-point colours, 2 px): "
            << "clear + draw + image() " << ms << " ms per image, writePng " << png_ms << " ms" << std::endl;
  RecordProperty("ms_per_image", std::to_string(ms));
  EXPECT_LT(ms, 5000.0);
}
