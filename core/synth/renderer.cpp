#include "core/synth/renderer.h"

#include <algorithm>
#include <atomic>
#include <filesystem>
#include <numeric>

#include <opencv2/imgproc.hpp>

#include "core/image/image_codecs.h"
#include "core/util/atomic_file.h"

namespace ogsgg::synth {
namespace {

cv::Scalar bgr(unsigned rgb, double light = 1.0) {
  auto c = [&](int shift) { return std::clamp(((rgb >> shift) & 0xFF) * light, 0.0, 255.0); };
  return {c(0), c(8), c(16)};
}

cv::Point pt(double x, double y) { return {static_cast<int>(std::lround(x)), static_cast<int>(std::lround(y))}; }

void drawObject(cv::Mat& img, const Object3& o, const ClassInfo& info, cv::RNG& rng) {
  const double x = o.box.x, y = o.box.y, w = o.box.w, h = o.box.h;
  if (w < 2 || h < 2) return;
  const double light = std::clamp(1.15 - o.depth / 25.0, 0.55, 1.1);
  const cv::Scalar base = bgr(o.colour, light), dark = bgr(o.colour, light * 0.6), pale = bgr(o.colour, std::min(1.4, light * 1.3));
  const cv::Scalar outline(30, 30, 30);
  const int lw = std::max(1, static_cast<int>(w / 60));
  auto rect = [&](double x0, double y0, double x1, double y1, const cv::Scalar& c) { cv::rectangle(img, pt(x0, y0), pt(x1, y1), c, cv::FILLED); };
  const std::string& n = info.name;
  switch (info.kind) {
    case Kind::Person: {
      const double head = std::min(w * 0.45, h * 0.16);
      const cv::Scalar skin = bgr(0xe0b090 - (static_cast<unsigned>(rng.uniform(0, 4)) * 0x181410), light);
      rect(x + w * 0.28, y + h * 0.55, x + w * 0.45, y + h, bgr(0x2a2a3a, light));  // legs
      rect(x + w * 0.55, y + h * 0.55, x + w * 0.72, y + h, bgr(0x2a2a3a, light));
      cv::ellipse(img, cv::RotatedRect(cv::Point2f(static_cast<float>(x + w / 2), static_cast<float>(y + h * 0.37)),
                                       cv::Size2f(static_cast<float>(w * 0.8), static_cast<float>(h * 0.42)), 0), base, cv::FILLED);
      rect(x + w * 0.05, y + h * 0.22, x + w * 0.2, y + h * 0.5, base);  // arms
      rect(x + w * 0.8, y + h * 0.22, x + w * 0.95, y + h * 0.5, base);
      cv::circle(img, pt(x + w / 2, y + head), static_cast<int>(head), skin, cv::FILLED);
      cv::circle(img, pt(x + w / 2, y + head * 0.7), static_cast<int>(head * 0.95), bgr(0x3a2a1a, light), lw, cv::LINE_AA);  // hair line
      break;
    }
    case Kind::Seat:
      if (n == "sofa") {
        rect(x, y + h * 0.35, x + w, y + h * 0.9, base);
        rect(x, y, x + w, y + h * 0.45, dark);
        rect(x, y + h * 0.3, x + w * 0.12, y + h * 0.9, dark);
        rect(x + w * 0.88, y + h * 0.3, x + w, y + h * 0.9, dark);
      } else {
        rect(x + w * 0.1, y, x + w * 0.9, y + h * 0.5, dark);           // back
        rect(x, y + h * 0.45, x + w, y + h * 0.6, base);                 // seat
        for (double lx : {0.08, 0.85}) rect(x + w * lx, y + h * 0.6, x + w * (lx + 0.08), y + h, dark);  // legs
      }
      break;
    case Kind::Surface:
      rect(x, y, x + w, y + h * 0.22, pale);  // top
      if (n == "counter" || n == "bed") {
        rect(x + w * 0.02, y + h * 0.22, x + w * 0.98, y + h, base);
        for (int k = 1; k < 4; ++k) cv::line(img, pt(x + w * k / 4, y + h * 0.3), pt(x + w * k / 4, y + h * 0.95), dark, lw);
      } else {
        for (double lx : {0.04, 0.9}) rect(x + w * lx, y + h * 0.2, x + w * (lx + 0.06), y + h, dark);
      }
      cv::rectangle(img, pt(x, y), pt(x + w, y + h * 0.22), outline, 1);
      break;
    case Kind::Small:
      if (n == "cup" || n == "mug" || n == "glass") {
        rect(x + w * 0.1, y, x + w * 0.78, y + h, n == "glass" ? bgr(0xc8e0f0, light) : base);
        cv::ellipse(img, pt(x + w * 0.8, y + h * 0.45), cv::Size(std::max(1, static_cast<int>(w * 0.18)), std::max(1, static_cast<int>(h * 0.22))), 0, -90, 90, dark, lw);
        cv::rectangle(img, pt(x + w * 0.1, y), pt(x + w * 0.78, y + h), outline, 1);
      } else if (n == "paper" || n == "book") {
        rect(x, y, x + w, y + h, base);
        for (double ly = y + h * 0.25; ly < y + h * 0.9; ly += std::max(2.0, h * 0.18)) cv::line(img, pt(x + w * 0.15, ly), pt(x + w * 0.85, ly), bgr(0x707070), 1);
      } else if (n == "pen" || n == "fork" || n == "knife") {
        cv::line(img, pt(x, y + h), pt(x + w, y), base, std::max(2, static_cast<int>(h / 2)), cv::LINE_AA);
      } else if (n == "food" || n == "pizza" || n == "apple" || n == "plate" || n == "bowl" || n == "banana" || n == "pillow") {
        cv::ellipse(img, cv::RotatedRect(cv::Point2f(static_cast<float>(x + w / 2), static_cast<float>(y + h / 2)),
                                         cv::Size2f(static_cast<float>(w), static_cast<float>(h)), 0), base, cv::FILLED);
        if (n == "pizza" || n == "food")
          for (int k = 0; k < 5; ++k) cv::circle(img, pt(x + w * rng.uniform(0.2, 0.8), y + h * rng.uniform(0.3, 0.7)), std::max(1, static_cast<int>(w / 12)), dark, cv::FILLED);
      } else if (n == "camera" || n == "phone" || n == "laptop") {
        rect(x, y, x + w, y + h, base);
        if (n == "camera") cv::circle(img, pt(x + w / 2, y + h / 2), std::max(1, static_cast<int>(std::min(w, h) / 3)), bgr(0x8090a0), cv::FILLED);
        else rect(x + w * 0.08, y + h * 0.1, x + w * 0.92, y + h * 0.7, bgr(0x4060a0, light));
      } else if (n == "appliance") {
        rect(x, y, x + w, y + h, base);
        rect(x + w * 0.1, y + h * 0.15, x + w * 0.6, y + h * 0.85, bgr(0x303030));
        cv::circle(img, pt(x + w * 0.8, y + h * 0.35), std::max(1, static_cast<int>(w / 14)), bgr(0xc02020), cv::FILLED);
      } else if (n == "bottle" || n == "vase") {
        rect(x + w * 0.15, y + h * 0.35, x + w * 0.85, y + h, base);
        rect(x + w * 0.35, y, x + w * 0.65, y + h * 0.4, base);
      } else if (n == "lamp" || n == "umbrella") {
        std::vector<cv::Point> shade{pt(x + w * 0.2, y), pt(x + w * 0.8, y), pt(x + w, y + h * 0.5), pt(x, y + h * 0.5)};
        cv::fillConvexPoly(img, shade, base);
        cv::line(img, pt(x + w / 2, y + h * 0.5), pt(x + w / 2, y + h), dark, lw + 1);
      } else if (n == "wheel") {
        cv::circle(img, pt(x + w / 2, y + h / 2), std::max(1, static_cast<int>(std::min(w, h) / 2)), base, cv::FILLED);
        cv::circle(img, pt(x + w / 2, y + h / 2), std::max(1, static_cast<int>(std::min(w, h) / 5)), bgr(0xa0a0a0), cv::FILLED);
      } else {
        rect(x, y, x + w, y + h, base);
        cv::rectangle(img, pt(x, y), pt(x + w, y + h), outline, 1);
      }
      break;
    case Kind::Wall:
      if (n == "window") {
        rect(x, y, x + w, y + h, bgr(0xf0f0f0, light));
        rect(x + w * 0.06, y + h * 0.06, x + w * 0.94, y + h * 0.94, base);
        cv::line(img, pt(x + w / 2, y), pt(x + w / 2, y + h), bgr(0xf0f0f0, light), lw + 1);
        cv::line(img, pt(x, y + h / 2), pt(x + w, y + h / 2), bgr(0xf0f0f0, light), lw + 1);
      } else if (n == "door" || n == "entrance") {
        rect(x, y, x + w, y + h, n == "entrance" ? bgr(0x303030, light) : base);
        cv::rectangle(img, pt(x, y), pt(x + w, y + h), dark, lw + 1);
        if (n == "door") cv::circle(img, pt(x + w * 0.82, y + h * 0.55), std::max(1, static_cast<int>(w / 16)), bgr(0xd0b040), cv::FILLED);
      } else if (n == "whiteboard") {
        rect(x, y, x + w, y + h, bgr(0xfafafa, light));
        cv::rectangle(img, pt(x, y), pt(x + w, y + h), bgr(0x909090), lw + 1);
        for (int k = 0; k < 3; ++k)
          cv::line(img, pt(x + w * rng.uniform(0.1, 0.4), y + h * (0.25 + 0.2 * k)), pt(x + w * rng.uniform(0.5, 0.9), y + h * (0.25 + 0.2 * k)),
                   bgr(k == 1 ? 0xc03030 : 0x3030c0), lw);
      } else if (n == "clock") {
        cv::circle(img, pt(x + w / 2, y + h / 2), std::max(1, static_cast<int>(std::min(w, h) / 2)), base, cv::FILLED);
        cv::line(img, pt(x + w / 2, y + h / 2), pt(x + w / 2, y + h * 0.15), outline, lw);
      } else {
        rect(x, y, x + w, y + h, base);
        cv::rectangle(img, pt(x, y), pt(x + w, y + h), dark, lw);
      }
      break;
    case Kind::Floor:
      if (n == "plant") {
        std::vector<cv::Point> pot{pt(x + w * 0.25, y + h * 0.65), pt(x + w * 0.75, y + h * 0.65), pt(x + w * 0.65, y + h), pt(x + w * 0.35, y + h)};
        cv::fillConvexPoly(img, pot, bgr(0x9a5a30, light));
        for (int k = 0; k < 7; ++k)
          cv::ellipse(img, cv::RotatedRect(cv::Point2f(static_cast<float>(x + w * rng.uniform(0.2, 0.8)), static_cast<float>(y + h * rng.uniform(0.1, 0.55))),
                                           cv::Size2f(static_cast<float>(w * 0.35), static_cast<float>(h * 0.2)), static_cast<float>(rng.uniform(0, 180))),
                      k % 2 ? base : pale, cv::FILLED);
      } else {  // walking frame
        for (double lx : {0.08, 0.88}) rect(x + w * lx, y, x + w * (lx + 0.05), y + h, base);
        rect(x + w * 0.08, y, x + w * 0.93, y + h * 0.06, base);
        rect(x + w * 0.08, y + h * 0.5, x + w * 0.93, y + h * 0.55, dark);
      }
      break;
    case Kind::Tall:
      if (n == "tree") {
        rect(x + w * 0.42, y + h * 0.5, x + w * 0.58, y + h, bgr(0x5a3a1a, light));
        cv::ellipse(img, cv::RotatedRect(cv::Point2f(static_cast<float>(x + w / 2), static_cast<float>(y + h * 0.32)),
                                         cv::Size2f(static_cast<float>(w), static_cast<float>(h * 0.64)), 0), base, cv::FILLED);
      } else if (n == "building") {
        rect(x, y, x + w, y + h, base);
        for (double wy = y + h * 0.08; wy < y + h * 0.9; wy += h * 0.15)
          for (double wx = x + w * 0.08; wx < x + w * 0.9; wx += w * 0.16) rect(wx, wy, wx + w * 0.08, wy + h * 0.08, bgr(0x80a0c0, light));
      } else if (n == "fence") {
        for (double fx = x; fx < x + w; fx += std::max(3.0, w / 14)) rect(fx, y, fx + std::max(1.0, w / 40), y + h, base);
        rect(x, y + h * 0.2, x + w, y + h * 0.28, base);
      } else {
        rect(x, y, x + w, y + h, base);
        if (n == "shelf" || n == "cabinet")
          for (int k = 1; k < 4; ++k) cv::line(img, pt(x, y + h * k / 4), pt(x + w, y + h * k / 4), dark, lw);
      }
      break;
    case Kind::Vehicle:
      if (n == "bike") {
        const int r = std::max(1, static_cast<int>(std::min(w * 0.3, h * 0.3)));
        cv::circle(img, pt(x + r, y + h - r), r, outline, lw + 1);
        cv::circle(img, pt(x + w - r, y + h - r), r, outline, lw + 1);
        cv::line(img, pt(x + r, y + h - r), pt(x + w / 2, y + h * 0.45), base, lw + 1);
        cv::line(img, pt(x + w - r, y + h - r), pt(x + w / 2, y + h * 0.45), base, lw + 1);
      } else {
        rect(x, y + h * 0.35, x + w, y + h * 0.85, base);
        rect(x + w * 0.15, y, x + w * 0.85, y + h * 0.4, n == "bus" ? base : dark);
        rect(x + w * 0.2, y + h * 0.06, x + w * 0.8, y + h * 0.3, bgr(0x90b0d0, light));
        for (double wx : {0.2, 0.8}) cv::circle(img, pt(x + w * wx, y + h * 0.85), std::max(1, static_cast<int>(h * 0.15)), bgr(0x101010), cv::FILLED);
      }
      break;
    case Kind::Animal:
      cv::ellipse(img, cv::RotatedRect(cv::Point2f(static_cast<float>(x + w * 0.5), static_cast<float>(y + h * 0.5)),
                                       cv::Size2f(static_cast<float>(w * 0.8), static_cast<float>(h * 0.5)), 0), base, cv::FILLED);
      cv::circle(img, pt(x + w * 0.85, y + h * 0.3), std::max(1, static_cast<int>(h * 0.2)), base, cv::FILLED);
      for (double lx : {0.25, 0.65}) rect(x + w * lx, y + h * 0.6, x + w * (lx + 0.08), y + h, dark);
      break;
    case Kind::Ground: {
      std::vector<cv::Point> poly{pt(x + w * 0.4, y), pt(x + w * 0.6, y), pt(x + w, y + h), pt(x, y + h)};
      cv::fillConvexPoly(img, poly, base);
      if (n == "street") cv::line(img, pt(x + w / 2, y), pt(x + w / 2, y + h), bgr(0xf0f0f0), lw + 1);
      break;
    }
    case Kind::Part:
      if (n == "head" || n == "face" || n == "tire" || n == "eye" || n == "hand")
        cv::ellipse(img, cv::RotatedRect(cv::Point2f(static_cast<float>(x + w / 2), static_cast<float>(y + h / 2)), cv::Size2f(static_cast<float>(w), static_cast<float>(h)), 0),
                    base, cv::FILLED);
      else rect(x, y, x + w, y + h, base);
      break;
    case Kind::Backdrop:
      if (n == "cloud") {
        cv::ellipse(img, cv::RotatedRect(cv::Point2f(static_cast<float>(x + w / 2), static_cast<float>(y + h / 2)), cv::Size2f(static_cast<float>(w), static_cast<float>(h)), 0),
                    pale, cv::FILLED);
      } else if (n == "mountain" || n == "hill") {
        std::vector<cv::Point> poly{pt(x, y + h), pt(x + w * 0.5, y), pt(x + w, y + h)};
        cv::fillConvexPoly(img, poly, base);
      } else if (n != "sky") {
        rect(x, y, x + w, y + h, base);
      }
      break;
    case Kind::Clothing:
      if (n == "hat") cv::ellipse(img, cv::RotatedRect(cv::Point2f(static_cast<float>(x + w / 2), static_cast<float>(y + h / 2)),
                                                       cv::Size2f(static_cast<float>(w), static_cast<float>(h)), 0), base, cv::FILLED);
      else rect(x + w * 0.1, y, x + w * 0.9, y + h, base);
      break;
  }
}

cv::Mat draw(const SynthScene& scene, Profile profile, bool withBoxes) {
  const World& w = scene.world;
  cv::Mat img(kHeight, kWidth, CV_8UC3);
  const double wallBottom = kHorizonV + kFocal * kCameraHeight / w.wallZ;
  for (int y = 0; y < kHeight; ++y) {
    const bool wall = y < (w.outdoor ? kHorizonV : wallBottom);
    const double t = wall ? 0.85 + 0.15 * y / kHeight : 0.75 + 0.35 * (y - wallBottom) / (kHeight - wallBottom);
    const cv::Scalar c = bgr(wall ? w.wallRgb : w.floorRgb, t);
    img.row(y).setTo(c);
  }
  // Floor boards (indoors): lines converging to the horizon, and joints spaced by perspective.
  if (!w.outdoor) {
    const cv::Scalar joint = bgr(w.floorRgb, 0.7);
    for (double x = -6; x <= 6; x += 0.8)
      cv::line(img, pt(kWidth / 2.0 + kFocal * x / w.wallZ, wallBottom), pt(kWidth / 2.0 + kFocal * x / 1.2, kHorizonV + kFocal * kCameraHeight / 1.2), joint, 1, cv::LINE_AA);
  }
  // Stable per-scene randomness for textures.
  uint64_t seed = 0x2545F4914F6CDD1Dull;
  for (const Object3& o : w.objects) seed = seed * 31 + static_cast<uint64_t>(static_cast<int64_t>(o.x * 1000)) + static_cast<uint64_t>(o.cls);  // x may be negative
  cv::RNG rng(seed);
  std::vector<size_t> order(w.objects.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return w.objects[a].depth > w.objects[b].depth; });
  const auto& classes = classesOf(profile);
  for (size_t i : order) drawObject(img, w.objects[i], classes[static_cast<size_t>(w.objects[i].cls)], rng);
  // Light: brighter in the middle of the image, falling off to the corners (compresses well, unlike noise).
  cv::Mat light(img.size(), CV_32FC1);
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) {
      const double dx = (x - kWidth / 2.0) / kWidth, dy = (y - kHeight / 2.0) / kHeight;
      light.at<float>(y, x) = static_cast<float>(1.08 - 0.45 * (dx * dx + dy * dy));
    }
  std::vector<cv::Mat> channels;
  cv::split(img, channels);
  for (cv::Mat& c : channels) {
    cv::Mat f;
    c.convertTo(f, CV_32F);
    f = f.mul(light);
    f.convertTo(c, CV_8U);
  }
  cv::merge(channels, img);
  if (withBoxes) {
    std::vector<int> count(classes.size(), 0);
    for (const SceneObject& o : scene.graph.objects) {
      const cv::Scalar c = bgr(0x000000 + (static_cast<unsigned>(o.cls) * 2654435761u) % 0xFFFFFF);
      cv::rectangle(img, pt(o.box.x, o.box.y), pt(o.box.x + o.box.w, o.box.y + o.box.h), cv::Scalar(c[0] / 2 + 100, c[1] / 2 + 60, c[2] / 2), 2);
      const std::string label = classes[static_cast<size_t>(o.cls)].name + " " + std::to_string(++count[static_cast<size_t>(o.cls)]);
      cv::putText(img, label, pt(o.box.x + 2, std::max(12.0, o.box.y + 12)), cv::FONT_HERSHEY_SIMPLEX, 0.4, cv::Scalar(0, 0, 0), 3, cv::LINE_AA);
      cv::putText(img, label, pt(o.box.x + 2, std::max(12.0, o.box.y + 12)), cv::FONT_HERSHEY_SIMPLEX, 0.4, cv::Scalar(255, 255, 255), 1, cv::LINE_AA);
    }
  }
  return img;
}

}  // namespace

Result<std::vector<unsigned char>> renderPng(const SynthScene& scene, Profile profile, bool withBoxes) {
  return encodePng(draw(scene, profile, withBoxes), 6);
}

Status writePngs(const SceneGenerator& gen, size_t n, const std::string& dir, const RunOptions& run, bool withBoxes) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) return makeFileError(dir, "cannot be created: " + ec.message());
  std::atomic<bool> failed{false};
  parallelFor(n, run, [&](size_t i) {
    const SynthScene sc = gen.scene(i);
    if (!writePng(sc, gen.profile(), (std::filesystem::path(dir) / (sc.graph.id + ".png")).string(), withBoxes)) failed = true;
  });
  if (failed) return makeFileError(dir, "could not write every image");
  return okStatus();
}

Status writePng(const SynthScene& scene, Profile profile, const std::string& path, bool withBoxes) {
  auto png = renderPng(scene, profile, withBoxes);
  if (!png) return makeFileError(path, png.error().message);
  return writeFileAtomic(path, std::string_view(reinterpret_cast<const char*>(png->data()), png->size()));
}

}  // namespace ogsgg::synth
