#include "pilepick/sensor/depth_camera.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <thread>

#include <embree3/rtcore.h>
#include <omp.h>

#include "pilepick/scene/catalog.h"
#include "pilepick/scene/scene.h"
#include "pilepick/sensor/depth_noise.h"
#include "embree_device.h"

namespace pilepick {
namespace {

int threadCount(int requested) {
  return requested > 0 ? requested : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

// Camera rays go to Embree in packets of 16 neighbouring pixels of a row: coherent
// rays share most of their BVH traversal.
constexpr int kLanes = 16;

// Per lane of a packet: the nearest surface and the set of objects the ray passes
// through. Extends the intersect context so the filter can reach it.
struct AllHitsContext {
  RTCIntersectContext base;
  const std::uint16_t* instance_of_geometry;
  std::size_t words;       // 64-bit words of object bits per lane
  std::uint64_t* objects;  // lane * words + (instance - 1) / 64: bit set when the ray meets it
  float t[kLanes];
  unsigned geom[kLanes];
  unsigned prim[kLanes];
  float ng[kLanes][3];
};

// Records the hit and rejects it, so traversal goes on to every surface on the ray.
// Ties in distance go to the lower (geometry, primitive), whatever the BVH's order.
void collectAllHits(const RTCFilterFunctionNArguments* args) {
  auto* ctx = reinterpret_cast<AllHitsContext*>(args->context);
  // Embree calls once per triangle hit with a mask of the lanes that hit it, often
  // one: scan the mask as bits instead of testing every lane. The call's width is that
  // of the CPU's SIMD (16 with AVX-512, 8 with AVX2, ...), not always the packet's.
  const unsigned N = std::min(args->N, 32u);
  std::uint32_t lanes = 0;
  for (unsigned i = 0; i < N; ++i) lanes |= static_cast<std::uint32_t>(args->valid[i] != 0) << i;
  for (; lanes; lanes &= lanes - 1) {
    const unsigned i = static_cast<unsigned>(__builtin_ctz(lanes));
    args->valid[i] = 0;
    // Without 16-wide SIMD Embree splits a packet into narrower ones, so lane i of the
    // call is not lane i of the packet: the ray's id says which it is.
    const unsigned l = RTCRayN_id(args->ray, N, i);
    if (l >= static_cast<unsigned>(kLanes)) continue;
    const unsigned g = RTCHitN_geomID(args->hit, N, i);
    const unsigned p = RTCHitN_primID(args->hit, N, i);
    const float t = RTCRayN_tfar(args->ray, N, i);
    const std::uint16_t inst = ctx->instance_of_geometry[g];
    if (inst) ctx->objects[l * ctx->words + ((inst - 1) >> 6)] |= std::uint64_t{1} << ((inst - 1) & 63);
    if (t < ctx->t[l] || (t == ctx->t[l] && (g < ctx->geom[l] || (g == ctx->geom[l] && p < ctx->prim[l])))) {
      ctx->t[l] = t;
      ctx->geom[l] = g;
      ctx->prim[l] = p;
      ctx->ng[l][0] = RTCHitN_Ng_x(args->hit, N, i);
      ctx->ng[l][1] = RTCHitN_Ng_y(args->hit, N, i);
      ctx->ng[l][2] = RTCHitN_Ng_z(args->hit, N, i);
    }
  }
}

// Resizes to w x h x c and fills, reusing the storage already there.
template <typename T>
void reset(Image<T>& img, int w, int h, int c, T fill) {
  img.width = w;
  img.height = h;
  img.channels = c;
  img.data.assign(static_cast<std::size_t>(w) * h * c, fill);
}

// Sets the size, keeping the storage and leaving values unset.
template <typename T>
void shape(Image<T>& img, int w, int h, int c) {
  img.width = w;
  img.height = h;
  img.channels = c;
  img.data.resize(static_cast<std::size_t>(w) * h * c);
}

// Writes row v of the organized cloud from the depth image (NaN stays NaN).
void backProjectRow(Frame& frame, int v) {
  const CameraModel& c = frame.camera;
  const auto sx = static_cast<float>(1 / c.fx), sy = static_cast<float>((v - c.cy) / c.fy);
  const auto cx = static_cast<float>(c.cx);
  float* p = &frame.cloud.at(0, v);
  for (int u = 0; u < c.width; ++u, p += 3) {
    const float z = frame.depth.at(u, v);
    p[0] = z * (static_cast<float>(u) - cx) * sx;
    p[1] = z * sy;
    p[2] = z;
  }
}

void attachMesh(RTCDevice dev, RTCScene scene, const TriangleMesh& mesh, unsigned id) {
  RTCGeometry geom = rtcNewGeometry(dev, RTC_GEOMETRY_TYPE_TRIANGLE);
  auto* v = static_cast<float*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_VERTEX, 0, RTC_FORMAT_FLOAT3,
                                                        3 * sizeof(float), mesh.vertices.size()));
  for (std::size_t i = 0; i < mesh.vertices.size(); ++i)
    for (int k = 0; k < 3; ++k) v[3 * i + k] = mesh.vertices[i][k];
  auto* idx = static_cast<unsigned*>(rtcSetNewGeometryBuffer(geom, RTC_BUFFER_TYPE_INDEX, 0, RTC_FORMAT_UINT3,
                                                             3 * sizeof(unsigned), mesh.triangles.size()));
  for (std::size_t i = 0; i < mesh.triangles.size(); ++i)
    for (int k = 0; k < 3; ++k) idx[3 * i + k] = mesh.triangles[i][k];
  rtcCommitGeometry(geom);
  rtcAttachGeometryByID(scene, geom, id);
  rtcReleaseGeometry(geom);
}

// Linear shading value to 8-bit sRGB.
std::uint8_t toSrgb8(float linear) {
  const float c = std::clamp(linear, 0.f, 1.f);
  const float s = c <= 0.0031308f ? 12.92f * c : 1.055f * std::pow(c, 1 / 2.4f) - 0.055f;
  return static_cast<std::uint8_t>(std::lround(s * 255));
}

}  // namespace

struct DepthCamera::Impl {
  RTCScene scene = nullptr;             // every body
  RTCScene backdrop_scene = nullptr;    // bin floor and table
  RTCScene foreground_scene = nullptr;  // objects and walls
  std::vector<Body> bodies;                  // index = geometry id
  std::vector<std::uint16_t> instance_of;    // geometry id -> instance (0 = background)
  std::vector<Eigen::Isometry3f> local_of;   // geometry id -> local_T_world
  std::size_t objects = 0;
  Eigen::Matrix3f rotation;                  // world_R_camera
  Eigen::Vector3f origin;

  // World direction of pixel (u, v), scaled so that its camera-frame z is 1: the
  // hit distance is then the pixel's Z-depth.
  Eigen::Vector3f direction(const CameraModel& c, int u, int v) const {
    const Eigen::Vector3f d((u - c.cx) / c.fx, (v - c.cy) / c.fy, 1.f);
    return rotation * d;
  }

  void initRay(RTCRayHit& rh, const Eigen::Vector3f& dir, const CameraModel& c) const {
    rh.ray.org_x = origin.x();
    rh.ray.org_y = origin.y();
    rh.ray.org_z = origin.z();
    rh.ray.dir_x = dir.x();
    rh.ray.dir_y = dir.y();
    rh.ray.dir_z = dir.z();
    rh.ray.tnear = static_cast<float>(c.near);
    rh.ray.tfar = static_cast<float>(c.far);
    rh.ray.mask = 0xffffffffu;
    rh.ray.flags = 0;
    rh.ray.time = 0;
    rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  }

  void initLane(RTCRayHit16& rh, int l, const Eigen::Vector3f& dir, const CameraModel& c) const {
    rh.ray.org_x[l] = origin.x();
    rh.ray.org_y[l] = origin.y();
    rh.ray.org_z[l] = origin.z();
    rh.ray.dir_x[l] = dir.x();
    rh.ray.dir_y[l] = dir.y();
    rh.ray.dir_z[l] = dir.z();
    rh.ray.tnear[l] = static_cast<float>(c.near);
    rh.ray.tfar[l] = static_cast<float>(c.far);
    rh.ray.mask[l] = 0xffffffffu;
    rh.ray.flags[l] = 0;
    rh.ray.time[l] = 0;
    rh.ray.id[l] = static_cast<unsigned>(l);
    rh.hit.geomID[l] = RTC_INVALID_GEOMETRY_ID;
    rh.hit.instID[0][l] = RTC_INVALID_GEOMETRY_ID;
  }
};

DepthCamera::DepthCamera(const CameraModel& camera, std::vector<Body> bodies, const std::string& embree_config)
    : camera_(camera), impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.bodies = std::move(bodies);
  m.rotation = camera.pose.linear().cast<float>();
  m.origin = camera.pose.translation().cast<float>();
  std::vector<bool> seen;
  for (const Body& b : m.bodies) {
    if (b.instance == 0) continue;
    if (b.instance > seen.size()) seen.resize(b.instance, false);
    if (seen[b.instance - 1]) throw std::invalid_argument("DepthCamera: instance used twice");
    seen[b.instance - 1] = true;
  }
  if (std::find(seen.begin(), seen.end(), false) != seen.end())
    throw std::invalid_argument("DepthCamera: instances must be 1..N without gaps");
  m.objects = seen.size();

  // Three structures over the same geometry ids: everything (first hits, the bare
  // reference), the backdrop alone (where each ray ends), and all else (the all-hits
  // walk, cut at the backdrop so it never visits the floor's underside or the table).
  const RTCDevice dev = sensor_detail::embreeDevice(embree_config);
  m.scene = rtcNewScene(dev);
  m.backdrop_scene = rtcNewScene(dev);
  m.foreground_scene = rtcNewScene(dev);
  rtcSetSceneFlags(m.foreground_scene, RTC_SCENE_FLAG_CONTEXT_FILTER_FUNCTION);
  for (std::size_t g = 0; g < m.bodies.size(); ++g) {
    const Body& b = m.bodies[g];
    attachMesh(dev, m.scene, b.mesh, static_cast<unsigned>(g));
    attachMesh(dev, b.backdrop ? m.backdrop_scene : m.foreground_scene, b.mesh, static_cast<unsigned>(g));
    m.instance_of.push_back(b.instance);
    m.local_of.push_back(b.pose.inverse().cast<float>());
  }
  for (RTCScene scene : {m.scene, m.backdrop_scene, m.foreground_scene}) rtcCommitScene(scene);
}

DepthCamera::~DepthCamera() {
  if (!impl_) return;
  for (RTCScene scene : {impl_->scene, impl_->backdrop_scene, impl_->foreground_scene})
    if (scene) rtcReleaseScene(scene);
}

void DepthCamera::castBare(std::vector<float>& t, int threads, bool packets) const {
  const CameraModel& c = camera_;
  const Impl& m = *impl_;
  t.assign(static_cast<std::size_t>(c.width) * c.height, 0.f);
#pragma omp parallel for schedule(dynamic, 4) num_threads(threadCount(threads))
  for (int v = 0; v < c.height; ++v) {
    RTCIntersectContext ctx;
    rtcInitIntersectContext(&ctx);
    ctx.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    float* row = &t[static_cast<std::size_t>(v) * c.width];
    if (!packets) {
      for (int u = 0; u < c.width; ++u) {
        RTCRayHit rh;
        m.initRay(rh, m.direction(c, u, v), c);
        rtcIntersect1(m.scene, &ctx, &rh);
        row[u] = rh.ray.tfar;
      }
      continue;
    }
    for (int u0 = 0; u0 < c.width; u0 += kLanes) {
      const int lanes = std::min(kLanes, c.width - u0);
      alignas(64) int valid[kLanes];
      alignas(64) RTCRayHit16 rh;
      for (int l = 0; l < kLanes; ++l) {
        valid[l] = l < lanes ? -1 : 0;
        m.initLane(rh, l, m.direction(c, u0 + std::min(l, lanes - 1), v), c);
      }
      rtcIntersect16(valid, m.scene, &ctx, &rh);
      for (int l = 0; l < lanes; ++l) row[u0 + l] = rh.ray.tfar[l];
    }
  }
}

Frame DepthCamera::render(const RenderOptions& options) const {
  Frame frame;
  render(options, frame);
  return frame;
}

void DepthCamera::render(const RenderOptions& options, Frame& frame) const {
  const Impl& m = *impl_;
  const CameraModel& c = camera_;
  const int w = c.width, h = c.height;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  frame.camera = c;
  // Every pixel of depth, cloud and the visible map is written below: no fill needed.
  shape(frame.depth, w, h, 1);
  shape(frame.cloud, w, h, 3);
  if (options.rgb)
    reset(frame.rgb, w, h, 3, std::uint8_t{0});
  else
    frame.rgb = {};
  frame.objects.resize(options.masks ? m.objects : 0);
  std::vector<std::uint8_t*> full(frame.objects.size());
  if (options.masks) {
    shape(frame.visible, w, h, 1);
    for (const Body& b : m.bodies) {
      if (!b.instance) continue;
      FrameObject& o = frame.objects[b.instance - 1];
      o.class_name = b.class_name;
      o.class_id = b.class_id;
      reset(o.full, w, h, 1, std::uint8_t{0});
      full[b.instance - 1] = o.full.data.data();
    }
  } else {
    frame.visible = {};
  }
  const std::size_t words = std::max<std::size_t>(1, (m.objects + 63) / 64);
  const Eigen::Vector3f light = options.lighting.direction.normalized();

#pragma omp parallel for schedule(dynamic, 4) num_threads(threadCount(options.threads))
  for (int v = 0; v < h; ++v) {
    std::vector<std::uint64_t> bits(words * kLanes);
    AllHitsContext ctx;
    rtcInitIntersectContext(&ctx.base);
    ctx.base.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    ctx.base.filter = collectAllHits;
    ctx.instance_of_geometry = m.instance_of.data();
    ctx.words = words;
    ctx.objects = bits.data();
    RTCIntersectContext plain;
    rtcInitIntersectContext(&plain);
    plain.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
    for (int u0 = 0; u0 < w; u0 += kLanes) {
      const int lanes = std::min(kLanes, w - u0);
      alignas(64) int valid[kLanes];  // Embree requires packet-aligned masks
      alignas(64) RTCRayHit16 rh;
      Eigen::Vector3f dir[kLanes];
      for (int l = 0; l < kLanes; ++l) {
        valid[l] = l < lanes ? -1 : 0;
        dir[l] = m.direction(c, u0 + std::min(l, lanes - 1), v);
        m.initLane(rh, l, dir[l], c);
      }
      if (options.masks) {
        // Where each ray ends (bin floor, table), then every object and wall in front.
        rtcIntersect16(valid, m.backdrop_scene, &plain, &rh);
        std::fill(bits.begin(), bits.end(), 0);
        for (int l = 0; l < kLanes; ++l) {
          const bool ends = rh.hit.geomID[l] != RTC_INVALID_GEOMETRY_ID;
          ctx.t[l] = ends ? rh.ray.tfar[l] : std::numeric_limits<float>::infinity();
          ctx.geom[l] = rh.hit.geomID[l];
          ctx.prim[l] = rh.hit.primID[l];
          ctx.ng[l][0] = rh.hit.Ng_x[l], ctx.ng[l][1] = rh.hit.Ng_y[l], ctx.ng[l][2] = rh.hit.Ng_z[l];
          rh.hit.geomID[l] = RTC_INVALID_GEOMETRY_ID;
        }
        rtcIntersect16(valid, m.foreground_scene, &ctx.base, &rh);
      } else {  // the first hit is enough without full masks
        rtcIntersect16(valid, m.scene, &plain, &rh);
        for (int l = 0; l < kLanes; ++l) {
          ctx.t[l] = rh.ray.tfar[l];
          ctx.geom[l] = rh.hit.geomID[l];
          ctx.ng[l][0] = rh.hit.Ng_x[l], ctx.ng[l][1] = rh.hit.Ng_y[l], ctx.ng[l][2] = rh.hit.Ng_z[l];
        }
      }
      for (int l = 0; l < lanes; ++l) {
        const std::size_t i = static_cast<std::size_t>(v) * w + u0 + l;
        if (options.masks)
          for (std::size_t k = 0; k < words; ++k)
            for (std::uint64_t b = bits[l * words + k]; b; b &= b - 1) full[k * 64 + __builtin_ctzll(b)][i] = 1;
        const unsigned geom = ctx.geom[l];
        const bool hit = geom != RTC_INVALID_GEOMETRY_ID;
        if (options.masks) frame.visible.data[i] = hit ? m.instance_of[geom] : 0;
        frame.depth.data[i] = hit ? ctx.t[l] : nan;
        if (!hit) continue;
        const float t = ctx.t[l];
        if (options.rgb) {
          Eigen::Vector3f n = Eigen::Vector3f(ctx.ng[l][0], ctx.ng[l][1], ctx.ng[l][2]).normalized();
          if (n.dot(dir[l]) > 0) n = -n;  // inner faces of bowls and cups face the camera too
          const Body& body = m.bodies[geom];
          const Eigen::Vector3f local = m.local_of[geom] * (m.origin + t * dir[l]);
          const Eigen::Vector3f albedo = body.appearance.albedo(local, body.local_box);
          const float shade = options.lighting.ambient + options.lighting.diffuse * std::max(0.f, n.dot(light));
          for (int k = 0; k < 3; ++k) frame.rgb.data[i * 3 + k] = toSrgb8(albedo[k] * shade);
        }
      }
    }
    if (!c.noise.enabled) backProjectRow(frame, v);  // while the row is still in cache
  }

  if (c.noise.enabled) {
    frame.depth = applyDepthNoise(frame.depth, c.noise);
    for (int v = 0; v < h; ++v) backProjectRow(frame, v);
  }
}

std::vector<Body> bodiesOf(const Scene& scene, const Catalog& catalog) {
  std::vector<Body> bodies;
  // The bin: grey-blue plastic with a fine checker so its floor has texture.
  Appearance bin_look;
  bin_look.colour = {0.30f, 0.38f, 0.48f};
  bin_look.label_colour = {0.26f, 0.33f, 0.42f};
  bin_look.pattern = LabelPattern::Checker;
  bin_look.count = 40;
  const Eigen::AlignedBox3f bin_box = bounds(transformed(binMesh(scene.bin), scene.bin.pose.inverse()));
  for (BinPart part : {BinPart::Floor, BinPart::Walls})
    bodies.push_back({binMesh(scene.bin, part), bin_look, scene.bin.pose, bin_box, 0, part == BinPart::Floor, "bin", 0});
  const TriangleMesh table = tableMesh(scene.bin);
  if (!table.triangles.empty()) {
    Appearance wood;
    wood.colour = {0.55f, 0.40f, 0.26f};
    wood.label_colour = {0.50f, 0.36f, 0.23f};
    wood.pattern = LabelPattern::Stripes;
    wood.count = 3;
    bodies.push_back({table, wood, scene.bin.pose, bounds(transformed(table, scene.bin.pose.inverse())), 0, true, "table", 0});
  }
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const SceneObject& o = scene.objects[i];
    const ObjectClass* cls = catalog.find(o.class_name);
    if (!cls) throw std::invalid_argument("bodiesOf: unknown class " + o.class_name);
    Body b;
    b.mesh = objectMesh(o, catalog);
    b.appearance = cls->appearance;
    if (o.colour) b.appearance.colour = *o.colour;
    b.pose = o.pose;
    b.local_box = bounds(transformed(cls->mesh, Eigen::Isometry3d::Identity(), o.scale));
    b.instance = static_cast<std::uint16_t>(i + 1);
    b.class_name = o.class_name;
    b.class_id = o.class_id;
    bodies.push_back(std::move(b));
  }
  return bodies;
}

Frame renderScene(const Scene& scene, const Catalog& catalog, const RenderOptions& options) {
  return DepthCamera(scene.camera, bodiesOf(scene, catalog)).render(options);
}

}  // namespace pilepick
