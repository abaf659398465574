// Mesh import through assimp: OBJ, STL (ASCII and binary), PLY (ASCII and binary), written
// by the tests, and the errors for bad files.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <string>

#include "fxr/scene/mesh_import.hpp"
#include "scene_test_support.hpp"

namespace fxr::scene {
namespace {

using test::dot3;
using test::length3;
using test::ScratchDir;
using test::signed_volume;
using test::unit_face_normal;

// A unit cube of quads, counter-clockwise seen from outside, with texture coordinates and
// deliberately wrong normals in the file: the importer must ignore both.
const char* const kCubeObj = R"(# unit cube
o cube
v -0.5 -0.5 -0.5
v  0.5 -0.5 -0.5
v  0.5  0.5 -0.5
v -0.5  0.5 -0.5
v -0.5 -0.5  0.5
v  0.5 -0.5  0.5
v  0.5  0.5  0.5
v -0.5  0.5  0.5
vt 0 0
vt 1 0
vt 1 1
vt 0 1
vn 0 0 1
f 1/1/1 4/2/1 3/3/1 2/4/1
f 5/1/1 6/2/1 7/3/1 8/4/1
f 1/1/1 2/2/1 6/3/1 5/4/1
f 4/1/1 8/2/1 7/3/1 3/4/1
f 1/1/1 5/2/1 8/3/1 4/4/1
f 2/1/1 3/2/1 7/3/1 6/4/1
)";

// The tetrahedron (0,0,0), (1,0,0), (0,1,0), (0,0,1), outward faces, volume 1/6.
const Vec3d kTetra[4] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
const int kTetraFaces[4][3] = {{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};

std::string tetra_stl_ascii() {
  std::string s = "solid tetra\n";
  for (const auto& f : kTetraFaces) {
    s += "  facet normal 0 0 0\n    outer loop\n";
    for (int k : f) {
      s += "      vertex " + std::to_string(kTetra[k][0]) + " " + std::to_string(kTetra[k][1]) +
           " " + std::to_string(kTetra[k][2]) + "\n";
    }
    s += "    endloop\n  endfacet\n";
  }
  return s + "endsolid tetra\n";
}

std::vector<std::array<Vec3d, 3>> tetra_triangles() {
  std::vector<std::array<Vec3d, 3>> t;
  for (const auto& f : kTetraFaces) {
    t.push_back({kTetra[f[0]], kTetra[f[1]], kTetra[f[2]]});
  }
  return t;
}

const char* const kCubePly = R"(ply
format ascii 1.0
comment unit cube of quads
element vertex 8
property float x
property float y
property float z
element face 6
property list uchar int vertex_indices
end_header
-0.5 -0.5 -0.5
0.5 -0.5 -0.5
0.5 0.5 -0.5
-0.5 0.5 -0.5
-0.5 -0.5 0.5
0.5 -0.5 0.5
0.5 0.5 0.5
-0.5 0.5 0.5
4 0 3 2 1
4 4 5 6 7
4 0 1 5 4
4 3 7 6 2
4 0 4 7 3
4 1 2 6 5
)";

std::string tetra_ply_binary() {
  std::string s =
      "ply\nformat binary_little_endian 1.0\nelement vertex 4\nproperty float x\n"
      "property float y\nproperty float z\nelement face 4\n"
      "property list uchar int vertex_indices\nend_header\n";
  auto put = [&](const void* p, size_t n) {
    // The tests run on little-endian hosts (x86-64, arm); bytes are copied as they are.
    s.append(static_cast<const char*>(p), n);
  };
  for (const Vec3d& v : kTetra) {
    for (double c : v) {
      const auto f = static_cast<float>(c);
      put(&f, 4);
    }
  }
  for (const auto& f : kTetraFaces) {
    const uint8_t n = 3;
    put(&n, 1);
    for (int k : f) {
      const int32_t i = k;
      put(&i, 4);
    }
  }
  return s;
}

/// Closed, counter-clockwise outside, every vertex normal on its face's side.
void expect_well_formed(const MeshData& m, double volume) {
  ASSERT_EQ(m.normals.size(), m.positions.size());
  EXPECT_NEAR(signed_volume(m), volume, 1e-6);
  for (size_t t = 0; t < m.triangle_count(); ++t) {
    const Vec3d f = unit_face_normal(m, t);
    for (int k = 0; k < 3; ++k) {
      const Vec3d& n = m.normals[m.indices[3 * t + k]];
      EXPECT_NEAR(length3(n), 1, 1e-12);
      EXPECT_GT(dot3(f, n), 0) << "triangle " << t;
    }
  }
  EXPECT_TRUE(test::edge_census(m).closed());
}

TEST(MeshImport, ObjQuadsAreTriangulatedAndFileNormalsIgnored) {
  const ScratchDir dir;
  const std::string path = dir.write("cube.obj", kCubeObj);
  MeshData m;
  std::string error;
  ASSERT_TRUE(import_mesh(path, ImportOptions{}, &m, &error)) << error;
  EXPECT_EQ(m.triangle_count(), 12u);
  EXPECT_EQ(m.positions.size(), 24u) << "crease 60: three normals per corner";
  expect_well_formed(m, 1.0);
  for (size_t t = 0; t < m.triangle_count(); ++t) {
    EXPECT_NEAR(dot3(unit_face_normal(m, t), m.normals[m.indices[3 * t]]), 1, 1e-12);
  }
}

TEST(MeshImport, ObjVerticesAreJoinedDespiteTextureCoordinates) {
  const ScratchDir dir;
  const std::string path = dir.write("cube.obj", kCubeObj);
  ImportOptions smooth;
  smooth.crease_angle_degrees = 180;
  MeshData m;
  std::string error;
  ASSERT_TRUE(import_mesh(path, smooth, &m, &error)) << error;
  EXPECT_EQ(m.positions.size(), 8u);
  expect_well_formed(m, 1.0);
  ImportOptions flat;
  flat.crease_angle_degrees = 0;
  ASSERT_TRUE(import_mesh(path, flat, &m, &error)) << error;
  EXPECT_EQ(m.positions.size(), 36u);
}

TEST(MeshImport, ObjNegativeIndicesAndLines) {
  const ScratchDir dir;
  const std::string path = dir.write("tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2\nf -3 -2 -1\n");
  MeshData m;
  std::string error;
  ASSERT_TRUE(import_mesh(path, ImportOptions{}, &m, &error)) << error;
  ASSERT_EQ(m.triangle_count(), 1u) << "the line is skipped";
  EXPECT_NEAR(unit_face_normal(m, 0)[2], 1, 1e-12);
  EXPECT_NEAR(m.normals[0][2], 1, 1e-12);
}

TEST(MeshImport, StlAscii) {
  const ScratchDir dir;
  const std::string path = dir.write("tetra.stl", tetra_stl_ascii());
  MeshData m;
  std::string error;
  ASSERT_TRUE(import_mesh(path, ImportOptions{}, &m, &error)) << error;
  EXPECT_EQ(m.triangle_count(), 4u);
  EXPECT_EQ(m.positions.size(), 12u) << "every tetrahedron edge is a crease at 60 degrees";
  expect_well_formed(m, 1.0 / 6);
}

TEST(MeshImport, StlBinaryIsJoinedByPosition) {
  const ScratchDir dir;
  const std::string path = dir.write("tetra.stl", test::binary_stl(tetra_triangles()));
  ImportOptions smooth;
  smooth.crease_angle_degrees = 180;
  MeshData m;
  std::string error;
  ASSERT_TRUE(import_mesh(path, smooth, &m, &error)) << error;
  EXPECT_EQ(m.triangle_count(), 4u);
  EXPECT_EQ(m.positions.size(), 4u) << "12 STL corners joined into 4 vertices";
  expect_well_formed(m, 1.0 / 6);
}

TEST(MeshImport, PlyAscii) {
  const ScratchDir dir;
  const std::string path = dir.write("cube.ply", kCubePly);
  MeshData m;
  std::string error;
  ASSERT_TRUE(import_mesh(path, ImportOptions{}, &m, &error)) << error;
  EXPECT_EQ(m.triangle_count(), 12u);
  EXPECT_EQ(m.positions.size(), 24u);
  expect_well_formed(m, 1.0);
}

TEST(MeshImport, PlyBinary) {
  const ScratchDir dir;
  const std::string path = dir.write("tetra.PLY", tetra_ply_binary());
  MeshData m;
  std::string error;
  ASSERT_TRUE(import_mesh(path, ImportOptions{}, &m, &error)) << error;
  EXPECT_EQ(m.triangle_count(), 4u);
  expect_well_formed(m, 1.0 / 6);
}

/// Import must fail; the message starts with the path and contains `what`.
void expect_import_error(const std::string& path, const std::string& what,
                         const ImportOptions& options = {}) {
  MeshData m;
  m.positions = {{7, 7, 7}};
  std::string error;
  EXPECT_FALSE(import_mesh(path, options, &m, &error));
  EXPECT_EQ(error.rfind(path + ": ", 0), 0u) << error;
  EXPECT_NE(error.find(what), std::string::npos) << error;
  EXPECT_EQ(error.find('\n'), std::string::npos) << "one line: " << error;
  EXPECT_EQ(m.positions.size(), 1u) << "the output is untouched on failure";
}

// Two unit quads meeting at x = 1 (both in z = 0, so smoothing joins them by position), each
// vertex with its quad's colour, as `fxr bake` writes them: the shared edge's two positions
// come twice, once per colour.
const char* const kTwoColourQuadsPly = R"(ply
format ascii 1.0
element vertex 8
property float x
property float y
property float z
property uchar red
property uchar green
property uchar blue
element face 2
property list uchar int vertex_indices
end_header
0 0 0 200 10 20
1 0 0 200 10 20
1 1 0 200 10 20
0 1 0 200 10 20
1 0 0 30 180 40
2 0 0 30 180 40
2 1 0 30 181 40
1 1 0 30 180 40
4 0 1 2 3
4 4 5 6 7
)";

TEST(MeshImportColours, VerticesAreSplitByColourAndKeepTheirBytes) {
  const ScratchDir dir;
  const std::string path = dir.write("quads.ply", kTwoColourQuadsPly);
  ImportOptions options;
  options.crease_angle_degrees = 180;  // smooth: the normals alone would join the shared edge
  options.vertex_colours = true;
  MeshData m;
  std::string error;
  ASSERT_TRUE(import_mesh(path, options, &m, &error)) << error;
  EXPECT_EQ(m.triangle_count(), 4u);
  ASSERT_EQ(m.positions.size(), 8u) << "the shared edge keeps one vertex per colour";
  ASSERT_EQ(m.colours.size(), 8u);
  ASSERT_EQ(m.normals.size(), 8u);
  for (size_t v = 0; v < m.positions.size(); ++v) {
    const Vec3d& p = m.positions[v];
    const bool right = p[0] > 1.5 || (p[0] > 0.5 && m.colours[v][0] == 30);
    const Rgb8Colour want = !right                       ? Rgb8Colour{200, 10, 20}
                            : (p[0] > 1.5 && p[1] > 0.5) ? Rgb8Colour{30, 181, 40}
                                                         : Rgb8Colour{30, 180, 40};
    EXPECT_EQ(m.colours[v], want) << "vertex " << v << " at (" << p[0] << ", " << p[1] << ")";
    EXPECT_NEAR(m.normals[v][2], 1, 1e-12) << "vertex " << v;
  }
  for (size_t t = 0; t < m.triangle_count(); ++t) {  // a triangle lies in one quad, one colour
    const uint8_t red = m.colours[m.indices[3 * t]][0];
    EXPECT_EQ(m.colours[m.indices[3 * t + 1]][0], red) << "triangle " << t;
    EXPECT_EQ(m.colours[m.indices[3 * t + 2]][0], red) << "triangle " << t;
  }

  // Without asking for them the colours are dropped and the edge is joined, as before.
  options.vertex_colours = false;
  ASSERT_TRUE(import_mesh(path, options, &m, &error)) << error;
  EXPECT_EQ(m.positions.size(), 6u);
  EXPECT_TRUE(m.colours.empty());
}

TEST(MeshImportColours, AFileWithoutColoursIsAnError) {
  const ScratchDir dir;
  ImportOptions options;
  options.vertex_colours = true;
  expect_import_error(dir.write("cube.ply", kCubePly),
                      "no vertex colours (a vertex-coloured object needs a colour per vertex)",
                      options);
  expect_import_error(dir.write("cube.obj", kCubeObj), "no vertex colours", options);
}

TEST(MeshImportErrors, MissingFile) {
  const ScratchDir dir;
  expect_import_error((dir.path() / "nothing.obj").string(), "no such file");
}

TEST(MeshImportErrors, DirectoryAndUnsupportedExtension) {
  const ScratchDir dir;
  std::filesystem::create_directories(dir.path() / "folder.obj");
  expect_import_error((dir.path() / "folder.obj").string(), "not a regular file");
  expect_import_error(dir.write("cube.off", "OFF\n"), "unsupported mesh format");
}

TEST(MeshImportErrors, EmptyFiles) {
  const ScratchDir dir;
  for (const char* name : {"empty.obj", "empty.stl", "empty.ply"}) {
    MeshData m;
    std::string error;
    const std::string path = dir.write(name, "");
    EXPECT_FALSE(import_mesh(path, ImportOptions{}, &m, &error)) << name;
    EXPECT_EQ(error.rfind(path + ": ", 0), 0u) << error;
  }
  expect_import_error(dir.write("points.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n"), "no triangles");
  expect_import_error(dir.write("line.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nl 1 2 3\n"),
                      "no triangles");
}

TEST(MeshImportErrors, ObjIndexOutOfRange) {
  const ScratchDir dir;
  expect_import_error(dir.write("bad.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n"), "out of range");
}

TEST(MeshImportErrors, PlyIndexOutOfRange) {
  const ScratchDir dir;
  const std::string ply =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n"
      "property float z\nelement face 1\nproperty list uchar int vertex_indices\nend_header\n"
      "0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n";
  MeshData m;
  std::string error;
  const std::string path = dir.write("bad.ply", ply);
  EXPECT_FALSE(import_mesh(path, ImportOptions{}, &m, &error));
  EXPECT_EQ(error.rfind(path + ": ", 0), 0u) << error;
}

TEST(MeshImportErrors, NonFiniteCoordinates) {
  const ScratchDir dir;
  for (double bad :
       {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
    auto t = tetra_triangles();
    t[2][1][0] = bad;
    expect_import_error(dir.write("nan.stl", test::binary_stl(t)), "NaN or infinite");
  }
}

TEST(MeshImportErrors, Budgets) {
  const ScratchDir dir;
  const std::string path = dir.write("cube.obj", kCubeObj);
  ImportOptions few_vertices;
  few_vertices.max_vertices = 23;
  expect_import_error(path, "24 vertices", few_vertices);
  expect_import_error(path, "exceed the vertex budget of 23", few_vertices);
  few_vertices.crease_angle_degrees = 180;  // 8 vertices fit
  MeshData m;
  std::string error;
  EXPECT_TRUE(import_mesh(path, few_vertices, &m, &error)) << error;
  ImportOptions few_triangles;
  few_triangles.max_triangles = 11;
  expect_import_error(path, "12 triangles exceed the triangle budget of 11", few_triangles);
}

TEST(MeshImportErrors, ContentFxrCannotReadIsRefusedNotDropped) {
  // assimp drops all of these without a word (not even a log warning).
  const ScratchDir dir;
  const std::string tri = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";
  expect_import_error(dir.write("curve.obj", tri + "cstype bspline\ndeg 3\ncurv 0 1 1 2 3\n"),
                      "line 5: 'cstype' (free-form geometry) is not supported: only polygons, "
                      "lines and points");
  expect_import_error(dir.write("surf.obj", tri + "surf 0 1 0 1 1 2 3\n"),
                      "line 5: 'surf' (free-form geometry) is not supported");
  expect_import_error(dir.write("unknown.obj", tri + "  frob 1 2\n"),
                      "line 5: unknown OBJ statement 'frob'");
  const std::string ply3 =
      "ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\nproperty float y\n";
  expect_import_error(
      dir.write("edge.ply", ply3 + "property float z\nelement face 1\nproperty list uchar int "
                                   "vertex_indices\nelement edge 1\nproperty int vertex1\nproperty "
                                   "int vertex2\nend_header\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n0 1\n"),
      "element 'edge' is not supported (fxr reads vertex, face and tristrips)");
  expect_import_error(dir.write("flat.ply", ply3 + "element face 1\nproperty list uchar int "
                                                   "vertex_indices\nend_header\n0 0\n1 0\n0 1\n3 0 "
                                                   "1 2\n"),
                      "the vertex element has no z property");
  expect_import_error(
      dir.write("noindex.ply", ply3 + "property float z\nelement face 1\nproperty "
                                      "list uchar int corners\nend_header\n0 0 0\n1 "
                                      "0 0\n0 1 0\n3 0 1 2\n"),
      "the face element has no vertex_indices list");
  // What fxr reads, and materials and groups it ignores, still import.
  MeshData m;
  std::string error;
  ASSERT_TRUE(import_mesh(dir.write("ok.obj", "# c\nmtllib none.mtl\no a\ng b\ns 1\nusemtl x\n" +
                                                  tri + "vt 0 0\nvn 0 0 1\nl 1 2\np 1\n"),
                          ImportOptions{}, &m, &error))
      << error;
  EXPECT_EQ(m.triangle_count(), 1u);
}

TEST(MeshImportErrors, TriangleBudgetIsCheckedBeforeReading) {
  const ScratchDir dir;
  ImportOptions three;
  three.max_triangles = 3;
  // f with 6 indices: 4 triangles.
  expect_import_error(dir.write("hex.obj",
                                "v 0 0 0\nv 1 0 0\nv 2 1 0\nv 1 2 0\nv 0 2 0\n"
                                "v -1 1 0\nf 1 2 3 4 5 6\n"),
                      "4 triangles exceed the triangle budget of 3", three);
  expect_import_error(dir.write("many.stl", test::binary_stl(std::vector<std::array<Vec3d, 3>>(
                                                4, tetra_triangles()[0]))),
                      "4 triangles exceed the triangle budget of 3", three);
  expect_import_error(dir.write("many.stl", tetra_stl_ascii()),
                      "4 triangles exceed the triangle budget of 3", three);
}

// A PLY header, ASCII or binary little-endian, of `vertices` x y z floats and `faces` faces
// of uchar-counted int indices.
std::string ply_header(const char* format, uint64_t vertices, uint64_t faces,
                       const char* count_type = "uchar") {
  return std::string("ply\nformat ") + format + " 1.0\nelement vertex " + std::to_string(vertices) +
         "\nproperty float x\nproperty float y\nproperty float z\nelement face " +
         std::to_string(faces) + "\nproperty list " + count_type +
         " int vertex_indices\nend_header\n";
}

// The body of one triangle: 3 vertices (36 bytes) and the face 0 1 2, binary little-endian,
// with a face count field of `count_bytes` bytes holding `count`.
std::string binary_triangle_body(uint32_t count = 3, int count_bytes = 1) {
  std::string s;
  const float v[9] = {0, 0, 0, 1, 0, 0, 0, 1, 0};
  s.append(reinterpret_cast<const char*>(v), sizeof v);
  s.append(reinterpret_cast<const char*>(&count), static_cast<size_t>(count_bytes));
  for (int32_t i = 0; i < 3; ++i) {
    s.append(reinterpret_cast<const char*>(&i), 4);
  }
  return s;
}

const char* const kAsciiTriangleBody = "0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n";

TEST(MeshImportPly, CountsTheBodyCannotHoldAreRefused) {
  // assimp used to accept this one with a million copies of face 0 1 2 (and to reserve
  // gigabytes for a claim of 999,999,999): every count is checked against the bytes.
  const ScratchDir dir;
  expect_import_error(
      dir.write("lie.ply", ply_header("ascii", 3, 1000000) + kAsciiTriangleBody),
      "face 1: the body ends before the values its header declares (at byte offset ");
  expect_import_error(dir.write("lie_v.ply", ply_header("ascii", 1000000, 1) + kAsciiTriangleBody),
                      "vertex 4: the body ends before the values its header declares");
  expect_import_error(
      dir.write("lie.ply", ply_header("binary_little_endian", 3, 1000000) + binary_triangle_body()),
      "face 1: the body ends before the values its header declares");
  expect_import_error(
      dir.write("lie.ply",
                ply_header("binary_little_endian", 999999999, 999999999) + binary_triangle_body()),
      "vertex 4: the body ends before");
  // The exact file is accepted; one byte more or less is not.
  const std::string exact = ply_header("binary_little_endian", 3, 1) + binary_triangle_body();
  MeshData m;
  std::string error;
  ASSERT_TRUE(import_mesh(dir.write("ok.ply", exact), ImportOptions{}, &m, &error)) << error;
  EXPECT_EQ(m.triangle_count(), 1u);
  ASSERT_TRUE(import_mesh(dir.write("ok.ply", ply_header("ascii", 3, 1) + kAsciiTriangleBody),
                          ImportOptions{}, &m, &error))
      << error;
  EXPECT_EQ(m.triangle_count(), 1u);
  expect_import_error(dir.write("long.ply", exact + "x"),
                      "the body holds more than its header declares (byte offset " +
                          std::to_string(exact.size()) + " is past the last element)");
  expect_import_error(dir.write("long.ply", ply_header("ascii", 3, 1) + kAsciiTriangleBody + "7"),
                      "the body holds more than its header declares");
  expect_import_error(dir.write("short.ply", exact.substr(0, exact.size() - 1)),
                      "face 0: a list of 3 values runs past the end of the file");
}

TEST(MeshImportPly, HugeListCountIsAClearError) {
  // A face list count of 0xFFFFFFFF used to end in "std::bad_alloc".
  const ScratchDir dir;
  expect_import_error(dir.write("big.ply", ply_header("binary_little_endian", 3, 1, "uint") +
                                               binary_triangle_body(0xFFFFFFFFu, 4)),
                      "face 0: a list of 4294967295 values runs past the end of the file");
  expect_import_error(dir.write("big.ply", ply_header("ascii", 3, 1, "uint") +
                                               "0 0 0\n1 0 0\n0 1 0\n4294967295 0 1 2\n"),
                      "face 0: a list of 4294967295 values: the body ends before");
  expect_import_error(
      dir.write("neg.ply", ply_header("ascii", 3, 1, "int") + "0 0 0\n1 0 0\n0 1 0\n-3 0 1 2\n"),
      "the list count -3");
}

TEST(MeshImportPly, TriangleBudgetIsCheckedFromTheFaces) {
  const ScratchDir dir;
  ImportOptions one;
  one.max_triangles = 1;
  expect_import_error(
      dir.write("quad.ply", ply_header("ascii", 4, 1) + "0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n"),
      "2 triangles exceed the triangle budget of 1", one);
}

const char* const kStripHeader =
    "ply\nformat ascii 1.0\nelement vertex 5\nproperty float x\nproperty float y\n"
    "property float z\nelement tristrips 1\nproperty list int int vertex_indices\nend_header\n"
    "0 0 0\n1 0 0\n0 1 0\n1 1 0\n0 2 0\n";

TEST(MeshImportPly, TriangleStripsBecomeTriangles) {
  // assimp alone keeps one triangle of a strip; the strip 0 1 2 3 4 is (0 1 2) (2 1 3) (2 3 4).
  const ScratchDir dir;
  ImportOptions flat;
  flat.crease_angle_degrees = 0;
  MeshData m;
  std::string error;
  ASSERT_TRUE(import_mesh(dir.write("strip.ply", std::string(kStripHeader) + "6 0 1 2 3 4 -1\n"),
                          flat, &m, &error))
      << error;
  ASSERT_EQ(m.triangle_count(), 3u);
  const Vec3d expected[3][3] = {{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}},
                                {{0, 1, 0}, {1, 0, 0}, {1, 1, 0}},
                                {{0, 1, 0}, {1, 1, 0}, {0, 2, 0}}};
  for (size_t t = 0; t < 3; ++t) {
    for (size_t k = 0; k < 3; ++k) {
      EXPECT_EQ(m.positions[m.indices[3 * t + k]], expected[t][k]) << "triangle " << t;
    }
    EXPECT_NEAR(unit_face_normal(m, t)[2], 1, 1e-12) << "counter-clockwise, triangle " << t;
  }
  // -1 restarts: 0 1 2 | 2 1 3 is two triangles, (0 1 2) and (2 1 3).
  ASSERT_TRUE(import_mesh(dir.write("strip.ply", std::string(kStripHeader) + "7 0 1 2 -1 2 1 3\n"),
                          flat, &m, &error))
      << error;
  EXPECT_EQ(m.triangle_count(), 2u);
  expect_import_error(dir.write("strip.ply", std::string(kStripHeader) + "3 0 1 9\n"),
                      "vertex index 9 of a triangle strip is out of range (the mesh has 5 ");
}

TEST(MeshImportPly, MemoryImportChecksTheBodyToo) {
  const std::string lie = ply_header("ascii", 3, 1000000) + kAsciiTriangleBody;
  MeshData m;
  std::string error;
  EXPECT_FALSE(
      import_mesh_from_memory(lie.data(), lie.size(), "ply", "mem", ImportOptions{}, &m, &error));
  EXPECT_NE(error.find("mem: face 1: the body ends before"), std::string::npos) << error;
}

}  // namespace
}  // namespace fxr::scene
