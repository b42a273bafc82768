#include "pilepick/sensor/view_renderer.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <unordered_set>

#include <embree3/rtcore.h>

#include "embree_device.h"
#include "pilepick/core/parallel.h"

namespace pilepick {
namespace {

// Corner k of a box has bit 0 set for +x, bit 1 for +y, bit 2 for +z. Faces go round
// their corners, so Embree's hit (u, v) runs along two edges of the face.
constexpr int kFaces[6][4] = {{0, 2, 6, 4}, {1, 5, 7, 3}, {0, 4, 5, 1}, {2, 3, 7, 6}, {0, 1, 3, 2}, {4, 6, 7, 5}};
constexpr int kFaceAxis[6] = {0, 0, 1, 1, 2, 2};
constexpr int kFaceSide[6] = {-1, 1, -1, 1, -1, 1};

// What shading needs of one quad: its colour and the lengths of its u and v edges.
struct QuadInfo {
  Rgb colour;
  float u_length = 0, v_length = 0;
};

// One Embree geometry and what its primitives look like.
struct Part {
  bool curves = false;
  std::vector<QuadInfo> quads;  // per primitive (quads)
  std::vector<Rgb> segments;    // per primitive (curves)
};

// A faint layer in the haze scene: how much each of its surfaces hides.
struct Haze {
  Rgb colour;
  float opacity = 0;
};

// Quads and their corners, gathered before they are handed to Embree.
struct QuadSoup {
  std::vector<float> vertices;  // x y z per corner, +1 float of padding Embree may read
  std::vector<unsigned> indices;  // 4 per quad
  std::vector<QuadInfo> info;

  void addBox(const Eigen::Vector3f corners[8], const Rgb& colour, const bool keep[6]) {
    const auto first = static_cast<unsigned>(vertices.size() / 3);
    for (int k = 0; k < 8; ++k) vertices.insert(vertices.end(), {corners[k].x(), corners[k].y(), corners[k].z()});
    for (int f = 0; f < 6; ++f) {
      if (!keep[f]) continue;
      for (int i = 0; i < 4; ++i) indices.push_back(first + static_cast<unsigned>(kFaces[f][i]));
      info.push_back({colour, (corners[kFaces[f][1]] - corners[kFaces[f][0]]).norm(),
                      (corners[kFaces[f][3]] - corners[kFaces[f][0]]).norm()});
    }
  }
};

// Blocks on the grid of their own size (octree leaves, voxels) are keyed by their cell;
// a face between two equal blocks of a layer is hidden from every side.
struct CellKey {
  std::uint64_t bits;
  bool operator==(const CellKey& o) const { return bits == o.bits; }
};
struct CellHash {
  std::size_t operator()(const CellKey& k) const { return std::hash<std::uint64_t>()(k.bits * 0x9e3779b97f4a7c15ull); }
};

bool gridCell(const ViewBlock& b, std::int64_t cell[3]) {
  for (int a = 0; a < 3; ++a) {
    const double s = b.size[a];
    if (!(s > 0) || s != b.size[0]) return false;
    const double x = b.centre[a] / s - 0.5;
    const double r = std::round(x);
    if (std::abs(x - r) > 1e-3 || std::abs(r) >= (1 << 19)) return false;
    cell[a] = static_cast<std::int64_t>(r);
  }
  return true;
}

CellKey keyOf(const std::int64_t cell[3], float size) {
  std::uint32_t size_bits = 0;
  std::memcpy(&size_bits, &size, sizeof size_bits);
  std::uint64_t k = size_bits & 0x3fffffu;  // the mantissa tells octree levels apart
  for (int a = 0; a < 3; ++a) k = k * 0x100000u + static_cast<std::uint64_t>(cell[a] + (1 << 19));
  return {k ^ (static_cast<std::uint64_t>(size_bits >> 23) << 58)};
}

void addBlocks(const std::vector<ViewBlock>& blocks, QuadSoup& soup) {
  std::unordered_set<CellKey, CellHash> cells;
  cells.reserve(blocks.size());
  std::vector<char> on_grid(blocks.size());
  std::vector<std::int64_t> cell_of(3 * blocks.size());
  for (std::size_t i = 0; i < blocks.size(); ++i) {
    on_grid[i] = gridCell(blocks[i], &cell_of[3 * i]);
    if (on_grid[i]) cells.insert(keyOf(&cell_of[3 * i], blocks[i].size[0]));
  }
  for (std::size_t i = 0; i < blocks.size(); ++i) {
    const ViewBlock& b = blocks[i];
    bool keep[6] = {true, true, true, true, true, true};
    if (on_grid[i])
      for (int f = 0; f < 6; ++f) {
        std::int64_t n[3] = {cell_of[3 * i], cell_of[3 * i + 1], cell_of[3 * i + 2]};
        n[kFaceAxis[f]] += kFaceSide[f];
        keep[f] = !cells.count(keyOf(n, b.size[0]));
      }
    if (std::none_of(keep, keep + 6, [](bool k) { return k; })) continue;
    Eigen::Vector3f corners[8];
    for (int k = 0; k < 8; ++k)
      corners[k] = b.centre + 0.5f * Eigen::Vector3f((k & 1) ? b.size.x() : -b.size.x(), (k & 2) ? b.size.y() : -b.size.y(),
                                                     (k & 4) ? b.size.z() : -b.size.z());
    soup.addBox(corners, b.colour, keep);
  }
}

void addBoxes(const std::vector<ViewBox>& boxes, QuadSoup& soup) {
  const bool keep[6] = {true, true, true, true, true, true};
  for (const ViewBox& x : boxes) {
    const Eigen::Matrix3d r = x.box.rotation.normalized().toRotationMatrix();
    Eigen::Vector3f corners[8];
    for (int k = 0; k < 8; ++k) {
      const Eigen::Vector3d local(((k & 1) ? 0.5 : -0.5) * x.box.size.x(), ((k & 2) ? 0.5 : -0.5) * x.box.size.y(),
                                  ((k & 4) ? 0.5 : -0.5) * x.box.size.z());
      corners[k] = (x.box.center + r * local).cast<float>();
    }
    soup.addBox(corners, x.colour, keep);
  }
}

// Counts, per faint layer, the surfaces a ray crosses, and lets it pass through them all.
struct HazeContext {
  RTCIntersectContext base;
  int crossings[8];
};

void countCrossing(const RTCFilterFunctionNArguments* args) {
  auto* ctx = reinterpret_cast<HazeContext*>(args->context);
  for (unsigned i = 0; i < args->N; ++i) {
    if (!args->valid[i]) continue;
    args->valid[i] = 0;
    const unsigned g = RTCHitN_geomID(args->hit, args->N, i);
    if (g < 8) ++ctx->crossings[g];
  }
}

constexpr std::size_t kMaxHazeLayers = 8;

}  // namespace

struct ViewRenderer::Impl {
  RTCScene opaque = nullptr;
  RTCScene haze = nullptr;
  std::vector<Part> parts;  // by geometry id of `opaque`
  std::vector<Haze> hazes;  // by geometry id of `haze`
  std::size_t primitives = 0;

  ~Impl() {
    if (opaque) rtcReleaseScene(opaque);
    if (haze) rtcReleaseScene(haze);
  }

  unsigned attachQuads(RTCScene scene, QuadSoup& soup, RTCFilterFunctionN filter = nullptr) {
    const RTCDevice dev = sensor_detail::embreeDevice();
    RTCGeometry g = rtcNewGeometry(dev, RTC_GEOMETRY_TYPE_QUAD);
    const std::size_t corners = soup.vertices.size() / 3;
    auto* v = static_cast<float*>(
        rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3, 3 * sizeof(float), corners));
    std::copy(soup.vertices.begin(), soup.vertices.end(), v);
    auto* q = static_cast<unsigned*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT4,
                                                             4 * sizeof(unsigned), soup.info.size()));
    std::copy(soup.indices.begin(), soup.indices.end(), q);
    if (filter) rtcSetGeometryIntersectFilterFunction(g, filter);
    rtcCommitGeometry(g);
    const unsigned id = rtcAttachGeometry(scene, g);
    rtcReleaseGeometry(g);
    primitives += soup.info.size();
    return id;
  }

  unsigned attachTubes(RTCScene scene, const std::vector<ViewTube>& tubes, Part& part) {
    std::vector<float> vertices;
    std::vector<unsigned> starts;
    for (const ViewTube& t : tubes) {
      for (std::size_t i = 0; i < t.points.size(); ++i) {
        if (i + 1 < t.points.size()) {
          starts.push_back(static_cast<unsigned>(vertices.size() / 4));
          part.segments.push_back(t.colour);
        }
        vertices.insert(vertices.end(), {t.points[i].x(), t.points[i].y(), t.points[i].z(), t.radius});
      }
    }
    const RTCDevice dev = sensor_detail::embreeDevice();
    RTCGeometry g = rtcNewGeometry(dev, RTC_GEOMETRY_TYPE_ROUND_LINEAR_CURVE);
    auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT4,
                                                          4 * sizeof(float), vertices.size() / 4));
    std::copy(vertices.begin(), vertices.end(), v);
    auto* s = static_cast<unsigned*>(
        rtcSetNewGeometryBuffer(g, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT, sizeof(unsigned), starts.size()));
    std::copy(starts.begin(), starts.end(), s);
    rtcCommitGeometry(g);
    const unsigned id = rtcAttachGeometry(scene, g);
    rtcReleaseGeometry(g);
    primitives += starts.size();
    return id;
  }
};

ViewRenderer::ViewRenderer(const ViewScene& scene) : impl_(std::make_unique<Impl>()) {
  const RTCDevice dev = sensor_detail::embreeDevice();
  impl_->opaque = rtcNewScene(dev);
  impl_->haze = rtcNewScene(dev);
  for (const ViewLayer& layer : scene.layers) {
    if (!layer.visible) continue;
    QuadSoup soup;
    addBlocks(layer.blocks, soup);
    addBoxes(layer.boxes, soup);
    if (layer.opacity < 1.f) {
      // Tubes of a faint layer are left out: a haze has no lines.
      if (soup.info.empty() || !(layer.opacity > 0.f) || impl_->hazes.size() == kMaxHazeLayers) continue;
      const unsigned id = impl_->attachQuads(impl_->haze, soup, countCrossing);
      impl_->hazes.resize(id + 1);
      impl_->hazes[id] = {soup.info.front().colour, layer.opacity};
      continue;
    }
    if (!soup.info.empty()) {
      const unsigned id = impl_->attachQuads(impl_->opaque, soup);
      Part part;
      part.quads = std::move(soup.info);
      impl_->parts.resize(id + 1);
      impl_->parts[id] = std::move(part);
    }
    const bool tubes = std::any_of(layer.tubes.begin(), layer.tubes.end(),
                                   [](const ViewTube& t) { return t.points.size() >= 2 && t.radius > 0; });
    if (tubes) {
      Part part;
      part.curves = true;
      std::vector<ViewTube> drawn;
      for (const ViewTube& t : layer.tubes)
        if (t.points.size() >= 2 && t.radius > 0) drawn.push_back(t);
      const unsigned id = impl_->attachTubes(impl_->opaque, drawn, part);
      impl_->parts.resize(id + 1);
      impl_->parts[id] = std::move(part);
    }
  }
  rtcCommitScene(impl_->opaque);
  rtcCommitScene(impl_->haze);
}

ViewRenderer::~ViewRenderer() = default;

std::size_t ViewRenderer::primitives() const { return impl_->primitives; }

namespace {

// The ray of pixel (u, v), its direction scaled so that the hit distance is the Z-depth.
void pixelRay(const CameraModel& c, int u, int v, RTCRay& ray) {
  const Eigen::Vector3d d = c.pose.linear() * Eigen::Vector3d((u - c.cx) / c.fx, (v - c.cy) / c.fy, 1.0);
  const Eigen::Vector3d o = c.pose.translation();
  ray.org_x = static_cast<float>(o.x());
  ray.org_y = static_cast<float>(o.y());
  ray.org_z = static_cast<float>(o.z());
  ray.dir_x = static_cast<float>(d.x());
  ray.dir_y = static_cast<float>(d.y());
  ray.dir_z = static_cast<float>(d.z());
  ray.tnear = 0.f;
  ray.tfar = std::numeric_limits<float>::infinity();
  ray.time = 0.f;
  ray.mask = 0xffffffffu;
  ray.id = 0;
  ray.flags = 0;
}

void checkCamera(const CameraModel& c) {
  if (c.width < 1 || c.height < 1 || c.width > 16384 || c.height > 16384 || !(c.fx > 0) || !(c.fy > 0))
    throw std::invalid_argument("view: the camera needs a size of 1 to 16384 px and positive focal lengths");
}

}  // namespace

Image<std::uint8_t> ViewRenderer::render(const CameraModel& camera, const ViewRenderOptions& options) const {
  checkCamera(camera);
  Image<std::uint8_t> image(camera.width, camera.height, 3);
  const Eigen::Vector3f light = Eigen::Vector3f(0.3f, -0.5f, 1.f).normalized();
  const float pixel = static_cast<float>(1.0 / std::min(camera.fx, camera.fy));  // metres per px at depth 1
  const Impl& m = *impl_;
  forEachIndex(static_cast<std::size_t>(camera.height), options.threads, [&](std::size_t row) {
    const int v = static_cast<int>(row);
    RTCIntersectContext plain;
    rtcInitIntersectContext(&plain);
    HazeContext haze;
    for (int u = 0; u < camera.width; ++u) {
      RTCRayHit rh;
      pixelRay(camera, u, v, rh.ray);
      rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
      rtcIntersect1(m.opaque, &plain, &rh);
      float c[3] = {static_cast<float>(options.background[0]), static_cast<float>(options.background[1]),
                    static_cast<float>(options.background[2])};
      const float depth = rh.ray.tfar;
      if (rh.hit.geomID != RTC_INVALID_GEOMETRY_ID) {
        const Part& part = m.parts[rh.hit.geomID];
        Eigen::Vector3f n(rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z);
        const Eigen::Vector3f d(rh.ray.dir_x, rh.ray.dir_y, rh.ray.dir_z);
        n.normalize();
        if (n.dot(d) > 0) n = -n;
        float shade = 0.30f + 0.55f * std::max(0.f, n.dot(light)) + 0.15f * std::abs(n.dot(d.normalized()));
        Rgb colour;
        if (part.curves) {
          colour = part.segments[rh.hit.primID];
        } else {
          const QuadInfo& q = part.quads[rh.hit.primID];
          colour = q.colour;
          const float px = pixel * depth;  // one pixel, in metres, at the hit
          if (options.outlines && q.u_length >= 3 * px && q.v_length >= 3 * px) {
            const float edge = std::min({rh.hit.u * q.u_length, (1 - rh.hit.u) * q.u_length, rh.hit.v * q.v_length,
                                         (1 - rh.hit.v) * q.v_length});
            if (edge < 0.75f * px) shade *= 0.6f;
          }
        }
        for (int k = 0; k < 3; ++k) c[k] = std::min(255.f, colour[k] * shade);
      }
      if (!m.hazes.empty()) {
        RTCRayHit hz;
        pixelRay(camera, u, v, hz.ray);
        hz.ray.tfar = depth;
        hz.hit.geomID = RTC_INVALID_GEOMETRY_ID;
        rtcInitIntersectContext(&haze.base);
        std::fill(std::begin(haze.crossings), std::end(haze.crossings), 0);
        rtcIntersect1(m.haze, &haze.base, &hz);
        // Order-free: each crossing of a layer's surface lets (1 - opacity) through.
        for (std::size_t g = 0; g < m.hazes.size(); ++g) {
          if (!haze.crossings[g]) continue;
          const float a = 1.f - std::pow(1.f - m.hazes[g].opacity, static_cast<float>(haze.crossings[g]));
          for (int k = 0; k < 3; ++k) c[k] = c[k] * (1 - a) + m.hazes[g].colour[k] * a;
        }
      }
      for (int k = 0; k < 3; ++k) image.at(u, v, k) = static_cast<std::uint8_t>(std::lround(c[k]));
    }
  });
  return image;
}

void ViewRenderer::castBare(const CameraModel& camera, std::vector<float>& t, int threads) const {
  checkCamera(camera);
  t.assign(static_cast<std::size_t>(camera.width) * camera.height, 0.f);
  forEachIndex(static_cast<std::size_t>(camera.height), threads, [&](std::size_t row) {
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    for (int u = 0; u < camera.width; ++u) {
      RTCRayHit rh;
      pixelRay(camera, u, static_cast<int>(row), rh.ray);
      rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
      rtcIntersect1(impl_->opaque, &ctx, &rh);
      t[row * camera.width + u] = rh.ray.tfar;
    }
  });
}

std::vector<CameraModel> standardViews(const Eigen::AlignedBox3f& bounds, const std::vector<std::string>& names,
                                       int width, int height) {
  if (bounds.isEmpty()) throw std::invalid_argument("view: nothing to frame");
  if (width < 16 || height < 16) throw std::invalid_argument("view: a view needs at least 16 x 16 px");
  const Eigen::Vector3d centre = bounds.center().cast<double>();
  const double radius = std::max(1e-3, 0.5 * static_cast<double>(bounds.diagonal().norm()));
  constexpr double kHalfAngle = 0.3;  // rad: the sphere around the bounds fills the smaller side
  const double distance = radius / std::sin(kHalfAngle);
  const double f = 0.5 * std::min(width, height) / std::tan(kHalfAngle);
  std::vector<CameraModel> views;
  for (const std::string& name : names) {
    Eigen::Vector3d from, up = Eigen::Vector3d::UnitZ();
    if (name == "top") {
      from = Eigen::Vector3d::UnitZ();
      up = Eigen::Vector3d::UnitY();
    } else if (name == "front") {
      from = -Eigen::Vector3d::UnitY();
    } else if (name == "side") {
      from = Eigen::Vector3d::UnitX();
    } else if (name == "iso") {
      from = Eigen::Vector3d(-1, -1, 1).normalized();
    } else {
      throw std::invalid_argument("view: unknown view \"" + name + "\" (top, front, side, iso)");
    }
    CameraModel c;
    c.width = width;
    c.height = height;
    c.fx = c.fy = f;
    c.cx = 0.5 * (width - 1);
    c.cy = 0.5 * (height - 1);
    c.near = std::max(1e-3, distance - 2 * radius);
    c.far = distance + 2 * radius;
    c.pose = lookAt(centre + distance * from, centre, up);
    views.push_back(c);
  }
  return views;
}

}  // namespace pilepick
