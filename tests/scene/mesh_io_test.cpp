#include <cstring>

#include <gtest/gtest.h>

#include "pilepick/core/error.h"
#include "pilepick/scene/mesh_io.h"
#include "pilepick/scene/shapes.h"
#include "temp_dir.h"

using namespace pilepick;
using pilepick::testing::TempDir;

namespace {

std::string binaryStl(const TriangleMesh& m, std::uint32_t claimed) {
  std::string s(80, ' ');
  s.append(reinterpret_cast<const char*>(&claimed), 4);
  for (const auto& t : m.triangles) {
    float rec[12] = {0};
    for (int k = 0; k < 3; ++k)
      for (int d = 0; d < 3; ++d) rec[3 + 3 * k + d] = m.vertices[t[k]][d];
    s.append(reinterpret_cast<const char*>(rec), 48);
    s.append(2, '\0');
  }
  return s;
}

std::string errorOf(const std::string& path) {
  try {
    readMesh(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST(MeshIo, PlyRoundTripKeepsTheShape) {
  TempDir dir;
  const TriangleMesh box = shapes::box(0.1, 0.2, 0.3);
  const TriangleMesh back = readMesh(dir.write("box.ply", encodePly(box)));
  EXPECT_EQ(back.triangles.size(), 12u);
  EXPECT_TRUE(isClosed(back));
  EXPECT_NEAR(signedVolume(back), 0.006, 1e-6);
}

TEST(MeshIo, BinaryAndAsciiStl) {
  TempDir dir;
  const TriangleMesh box = shapes::box(1, 1, 1);
  EXPECT_NEAR(signedVolume(readMesh(dir.write("b.stl", binaryStl(box, 12)))), 1.0, 1e-5);
  const std::string ascii =
      "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid t\n";
  EXPECT_EQ(readMesh(dir.write("a.stl", ascii)).triangles.size(), 1u);
}

TEST(MeshIo, ObjQuadsAreFanned) {
  TempDir dir;
  const auto m = readMesh(dir.write("q.obj", "# quad\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nf 1/1 2/2 3/3 4/4\n"));
  EXPECT_EQ(m.triangles.size(), 2u);
}

TEST(MeshIo, CorruptFilesNameFileElementAndProblem) {
  TempDir dir;
  const std::string p = dir.path().string() + "/";
  EXPECT_EQ(errorOf(dir.write("bad.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n")),
            p + "bad.obj: line 4: vertex index '9' out of range");
  EXPECT_EQ(errorOf(dir.write("nan.obj", "v 0 0 nan\nv 1 0 0\nv 0 1 0\nf 1 2 3\n")),
            p + "nan.obj: vertex 0: coordinate is not finite");
  EXPECT_EQ(errorOf(dir.write("empty.ply", "")), p + "empty.ply: empty file");
  EXPECT_EQ(errorOf(dir.write("trunc.stl", binaryStl(shapes::box(1, 1, 1), 1000000).substr(0, 300))),
            p + "trunc.stl: triangles: file truncated: header says 1000000 triangles");
  const std::string ply = encodePly(shapes::box(1, 1, 1));
  EXPECT_EQ(errorOf(dir.write("trunc.ply", ply.substr(0, ply.size() - 40))),
            p + "trunc.ply: face 7: truncated or bad vertex count");
  EXPECT_EQ(errorOf(dir.write("huge.ply", "ply\nformat binary_little_endian 1.0\nelement vertex 4000000000\n"
                                          "property float x\nproperty float y\nproperty float z\nelement face 1\n"
                                          "property list uchar int vertex_indices\nend_header\n")),
            p + "huge.ply: vertex: file truncated: header says 4000000000 vertices");
  EXPECT_EQ(errorOf(dir.write("x.dae", "<xml/>")), p + "x.dae: unknown mesh format '.dae' (expected .obj, .ply or .stl)");
  EXPECT_EQ(errorOf(p + "missing.obj"), p + "missing.obj: cannot open file (No such file or directory)");
}
