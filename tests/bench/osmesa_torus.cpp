// The benchmark scene torus-2304 (tools/scene/examples/torus-2304.json) through Mesa's OSMesa,
// OpenGL 1.x fixed function in floating point: the peer that `fxr_bench_report.sh` runs side by
// side with `fxr bench` under callgrind. Renders N frames into memory (RGB565, 16-bit depth),
// writes no file, and prints the covered pixels of the last frame.
//
//   osmesa_torus N        (GALLIUM_DRIVER=llvmpipe|softpipe, LP_NUM_THREADS=0 single thread)
#include <GL/gl.h>
#include <GL/osmesa.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <vector>

namespace {

constexpr int kWidth = 320;
constexpr int kHeight = 240;

struct Torus {
  std::vector<float> positions;
  std::vector<float> normals;
  std::vector<unsigned short> indices;
};

/// R = 1, r = 0.4, 48 x 24 segments, axis +z, analytic normals; counter-clockwise faces.
Torus make_torus() {
  constexpr int kMajor = 48;
  constexpr int kMinor = 24;
  constexpr double kPi = 3.14159265358979323846;
  Torus t;
  for (int i = 0; i < kMajor; ++i) {
    const double u = 2 * kPi * i / kMajor;
    for (int j = 0; j < kMinor; ++j) {
      const double v = 2 * kPi * j / kMinor;
      const double nx = std::cos(v) * std::cos(u);
      const double ny = std::cos(v) * std::sin(u);
      const double nz = std::sin(v);
      t.positions.insert(t.positions.end(), {static_cast<float>(std::cos(u) + 0.4 * nx),
                                             static_cast<float>(std::sin(u) + 0.4 * ny),
                                             static_cast<float>(0.4 * nz)});
      t.normals.insert(t.normals.end(),
                       {static_cast<float>(nx), static_cast<float>(ny), static_cast<float>(nz)});
    }
  }
  auto at = [](int i, int j) {
    return static_cast<unsigned short>(((i + kMajor) % kMajor) * kMinor + (j + kMinor) % kMinor);
  };
  for (int i = 0; i < kMajor; ++i) {
    for (int j = 0; j < kMinor; ++j) {
      t.indices.insert(t.indices.end(), {at(i, j), at(i + 1, j), at(i + 1, j + 1)});
      t.indices.insert(t.indices.end(), {at(i, j), at(i + 1, j + 1), at(i, j + 1)});
    }
  }
  return t;
}

}  // namespace

int main(int argc, char** argv) {
  const long frames = argc > 1 ? std::strtol(argv[1], nullptr, 10) : 1;
  if (frames < 1) {
    std::fprintf(stderr, "usage: osmesa_torus FRAMES (>= 1)\n");
    return 1;
  }
  OSMesaContext ctx = OSMesaCreateContextExt(OSMESA_RGB_565, 16, 0, 0, nullptr);
  if (ctx == nullptr) {
    std::fprintf(stderr, "osmesa_torus: OSMesaCreateContextExt failed\n");
    return 1;
  }
  std::vector<uint16_t> colour(static_cast<size_t>(kWidth) * kHeight);
  if (!OSMesaMakeCurrent(ctx, colour.data(), GL_UNSIGNED_SHORT_5_6_5, kWidth, kHeight)) {
    std::fprintf(stderr, "osmesa_torus: OSMesaMakeCurrent failed\n");
    return 1;
  }
  const Torus torus = make_torus();
  glViewport(0, 0, kWidth, kHeight);
  glMatrixMode(GL_PROJECTION);
  glLoadIdentity();
  // gluPerspective(60, 4/3, 0.1, 10) as a frustum.
  const double top = 0.1 * std::tan(30.0 * 3.14159265358979323846 / 180.0);
  glFrustum(-top * kWidth / kHeight, top * kWidth / kHeight, -top, top, 0.1, 10.0);
  glMatrixMode(GL_MODELVIEW);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glEnable(GL_CULL_FACE);
  glCullFace(GL_BACK);
  glShadeModel(GL_SMOOTH);
  glEnable(GL_LIGHTING);
  glEnable(GL_LIGHT0);
  const GLfloat global_ambient[] = {1, 1, 1, 1};
  const GLfloat black[] = {0, 0, 0, 1};
  const GLfloat white[] = {1, 1, 1, 1};
  glLightModelfv(GL_LIGHT_MODEL_AMBIENT, global_ambient);
  glLightfv(GL_LIGHT0, GL_AMBIENT, black);
  glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
  glLightfv(GL_LIGHT0, GL_SPECULAR, white);
  const GLfloat diffuse[] = {0.8f, 0.5f, 0.2f, 1};
  const GLfloat ambient[] = {0.08f, 0.05f, 0.02f, 1};
  const GLfloat specular[] = {0.5f, 0.5f, 0.5f, 1};
  glMaterialfv(GL_FRONT_AND_BACK, GL_DIFFUSE, diffuse);
  glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT, ambient);
  glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, specular);
  glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 16);
  glEnable(GL_NORMALIZE);
  glEnableClientState(GL_VERTEX_ARRAY);
  glEnableClientState(GL_NORMAL_ARRAY);
  glVertexPointer(3, GL_FLOAT, 0, torus.positions.data());
  glNormalPointer(GL_FLOAT, 0, torus.normals.data());
  glClearColor(0, 0, 0, 1);
  for (long k = 0; k < frames; ++k) {
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glLoadIdentity();
    glTranslatef(0, 0, -3.2f);                // camera at (0, 0, 3.2) looking at the origin, up +y
    const GLfloat to_light[] = {1, 1, 1, 0};  // directional, world space
    glLightfv(GL_LIGHT0, GL_POSITION, to_light);
    glRotatef(static_cast<GLfloat>(std::fmod(1.8 * k, 360.0)), 1, 0, 0);
    glRotatef(static_cast<GLfloat>(std::fmod(3.6 * k, 360.0)), 0, 1, 0);
    glDrawElements(GL_TRIANGLES, static_cast<GLsizei>(torus.indices.size()), GL_UNSIGNED_SHORT,
                   torus.indices.data());
    glFinish();
  }
  long covered = 0;
  for (uint16_t p : colour) {
    covered += p != 0 ? 1 : 0;
  }
  std::printf("frames %ld\ncovered_px_last_frame %ld\n", frames, covered);
  OSMesaDestroyContext(ctx);
  return 0;
}
