#include "pilepick/pipeline/paste_photos_job.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "pilepick/core/atomic_file.h"
#include "pilepick/core/camera.h"
#include "pilepick/core/error.h"
#include "pilepick/core/parallel.h"
#include "pilepick/core/random.h"
#include "pilepick/scene/catalog.h"
#include "pilepick/scene/scene.h"
#include "pilepick/sensor/depth_camera.h"
#include "pilepick/viz/png.h"

namespace pilepick {
namespace {

namespace fs = std::filesystem;

std::string numbered(const char* stem, int i) {
  char name[64];
  std::snprintf(name, sizeof name, "%s_%02d.png", stem, i);
  return name;
}

// One photo: the object alone, turned at random, seen from up to 45 degrees off straight
// down at 0.35 to 0.5 m; what no ray of it meets is the backdrop.
Image<std::uint8_t> photoOf(const std::string& class_name, const Catalog& catalog, const PastePhotosJob& job, Rng& rng) {
  Scene scene;
  SceneObject o;
  o.class_name = class_name;
  o.class_id = catalog.find(class_name)->id;
  o.pose = Eigen::Isometry3d(rng.rotation());
  scene.objects.push_back(o);
  CameraModel& c = scene.camera = atImageSize(CameraModel{}, job.width, job.height);
  const double tilt = rng.uniform(0, M_PI / 4), turn = rng.uniform(0, 2 * M_PI), distance = rng.uniform(0.35, 0.5);
  const Eigen::Vector3d eye(distance * std::sin(tilt) * std::cos(turn), distance * std::sin(tilt) * std::sin(turn), distance * std::cos(tilt));
  c.pose = lookAt(eye, Eigen::Vector3d::Zero(), Eigen::Vector3d(-std::sin(turn), std::cos(turn), 0));
  std::vector<Body> bodies;
  for (Body& b : bodiesOf(scene, catalog))
    if (b.instance != 0) bodies.push_back(std::move(b));
  RenderOptions options;
  options.threads = 1;
  options.masks = true;
  const Frame f = DepthCamera(c, std::move(bodies)).render(options);
  Image<std::uint8_t> photo = f.rgb;
  const auto bg = backdropColour(job.backdrop);
  for (std::size_t p = 0; p < f.visible.data.size(); ++p)
    if (f.visible.data[p] == 0)
      for (int k = 0; k < 3; ++k) photo.data[p * 3 + k] = bg[k];
  return photo;
}

// Smooth value noise in 0..1 at (x, y), one lattice cell `cell` pixels wide.
double valueNoise(double x, double y, double cell, std::uint64_t seed) {
  const double gx = x / cell, gy = y / cell;
  const long x0 = static_cast<long>(std::floor(gx)), y0 = static_cast<long>(std::floor(gy));
  auto at = [&](long i, long j) { return unitFromHash(mix64(seed ^ (static_cast<std::uint64_t>(i) * 0x9E3779B97F4A7C15ull) ^ (static_cast<std::uint64_t>(j) << 32))); };
  const double fx = gx - x0, fy = gy - y0, sx = fx * fx * (3 - 2 * fx), sy = fy * fy * (3 - 2 * fy);
  const double a = at(x0, y0) + (at(x0 + 1, y0) - at(x0, y0)) * sx;
  const double b = at(x0, y0 + 1) + (at(x0 + 1, y0 + 1) - at(x0, y0 + 1)) * sx;
  return a + (b - a) * sy;
}

// A texture of four kinds in turn: cloudy noise, wood-like rings, tiles, stripes; two
// colours drawn at random.
Image<std::uint8_t> texture(int index, const PastePhotosJob& job, Rng& rng) {
  const int w = job.background_width, h = job.background_height;
  Image<std::uint8_t> im(w, h, 3);
  double a[3], b[3];
  for (int k = 0; k < 3; ++k) {
    a[k] = rng.uniform(20, 235);
    b[k] = rng.uniform(20, 235);
  }
  const std::uint64_t seed = rng.next();
  const double cell = rng.uniform(20, 90), angle = rng.uniform(0, M_PI);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const double n = valueNoise(x, y, cell, seed) * 0.65 + valueNoise(x, y, cell / 4, seed + 1) * 0.35;
      const double u = x * std::cos(angle) + y * std::sin(angle);
      double t = n;
      switch (index % 4) {
        case 1: t = 0.5 + 0.5 * std::sin(u / cell * 2 * M_PI + 6 * n); break;
        case 2: t = ((static_cast<int>(x / cell) + static_cast<int>(y / cell)) % 2) * 0.7 + 0.3 * n; break;
        case 3: t = (std::fmod(u / cell + 1000, 1.0) < 0.5 ? 0.8 : 0.2) * 0.8 + 0.2 * n; break;
        default: break;
      }
      for (int k = 0; k < 3; ++k) im.at(x, y, k) = static_cast<std::uint8_t>(std::clamp(a[k] + (b[k] - a[k]) * t, 0.0, 255.0));
    }
  return im;
}

}  // namespace

void runPastePhotos(const PastePhotosJob& job, const Catalog& catalog) {
  std::vector<std::string> classes = job.classes.empty() ? catalog.classNames() : job.classes;
  for (const std::string& c : classes)
    if (!catalog.find(c)) throw InputError("--classes", "", "'" + c + "' is not a class of the catalog");
  if (job.views < 1 || job.views > 100) throw InputError("--views", "", "must be in 1..100");
  if (job.backgrounds < 0 || job.backgrounds > 1000) throw InputError("--backgrounds", "", "must be in 0..1000");
  if (job.width < 16 || job.height < 16 || job.width > 4096 || job.height > 4096)
    throw InputError("--size", "", "must be 16..4096 a side");
  const fs::path out = job.out;
  struct Work {
    std::string class_name;  // empty: a background
    int index;
  };
  std::vector<Work> work;
  for (const std::string& c : classes)
    for (int v = 0; v < job.views; ++v) work.push_back({c, v});
  for (int i = 0; i < job.backgrounds; ++i) work.push_back({"", i});
  forEachIndex(work.size(), job.threads, [&](std::size_t k) {
    const Work& w = work[k];
    Rng rng(seedFor(job.seed, seedFor(w.class_name.empty() ? 0 : catalog.find(w.class_name)->id, static_cast<std::uint64_t>(w.index))));
    if (w.class_name.empty())
      writeFileAtomically(out / "backgrounds" / numbered("texture", w.index), encodePng(texture(w.index, job, rng)));
    else
      writeFileAtomically(out / "photos" / w.class_name / numbered("view", w.index), encodePng(photoOf(w.class_name, catalog, job, rng)));
  });
}

}  // namespace pilepick
