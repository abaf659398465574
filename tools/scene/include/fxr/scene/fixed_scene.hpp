// A scene quantized for the fixed-point core: meshes as Q16.16 positions (the object's uniform
// scale applied first, so their precision does not depend on the mesh's units) and Q1.30 normals
// with 16-bit indices, materials and lights in the core's formats, and the per-frame
// matrices. Meshes and materials are quantized once, in load().
//
// plan_frame() still does a little double-precision work every frame, before anything
// reaches the core: each object's spin angle (degrees per frame times the frame number,
// reduced with fmod) is rounded to Q16.16 degrees; each light's direction is normalized
// (std::sqrt) and rounded to Q1.30, its position rounded to Q16.16, its spot cutoff turned
// into a cosine with std::cos; the light and ambient intensities are rounded to Q16.16. From
// those values on (the view transform of the lights, the rotation matrices from the core's
// fixed_sin / fixed_cos, the matrix products, the vertex stage and the raster) every step is
// fixed point. A firmware build takes the plan precomputed (fxr/app/compiled_scene.hpp).
#ifndef FXR_SCENE_FIXED_SCENE_HPP
#define FXR_SCENE_FIXED_SCENE_HPP

#include <string>
#include <vector>

#include "fxr/core.hpp"
#include "fxr/scene/scene.hpp"

namespace fxr::scene {

struct FixedMesh {
  std::vector<Vec3> positions;
  std::vector<Unit3> normals;
  std::vector<uint16_t> indices;
  std::vector<uint8_t> colours;  ///< empty, or red, green, blue per vertex (vertex-coloured)
  MeshView view() const {
    return MeshView{positions.data(),
                    normals.data(),
                    static_cast<uint32_t>(positions.size()),
                    indices.data(),
                    static_cast<uint32_t>(indices.size() / 3),
                    colours.empty() ? nullptr : colours.data()};
  }
};

struct FixedObject {
  FixedMesh mesh;
  Material material;
  Vec3 translation{0, 0, 0};
  int32_t scale = kOneQ16;  ///< always 1: load() applies the scale to the positions
  SpinDesc spin;
  /// MaterialDesc::translucent(): drawn after the opaque objects, back to front, with
  /// `surface` (alpha and alpha test as round(255 x), the blend mode).
  bool translucent = false;
  TranslucentSurface surface;
};

/// Everything one frame's draw needs, per object.
struct FramePlan {
  std::vector<MeshDraw> draws;  ///< one per object, in scene order
  std::vector<Light> lights;    ///< view space
  LightingModel lighting;       ///< points into `lights`
  /// Objects in the order they are drawn: the opaque ones in scene order, then the
  /// translucent ones by the view-space z of their origin (model_view.m[2][3]), smallest
  /// (farthest) first, equal ones in scene order.
  std::vector<size_t> drawing_order;
};

class FixedScene {
 public:
  /// Quantize; fails (returns false with a message) when a mesh has more than 65535
  /// vertices, an index out of range, or a value outside the fixed-point ranges.
  bool load(const Scene& scene, std::string* error);

  const Scene& desc() const { return desc_; }
  const std::vector<FixedObject>& objects() const { return objects_; }
  Viewport viewport() const { return make_viewport(desc_.width, desc_.height); }

  /// Matrices and view-space lights of frame k. The plan's lighting points into itself:
  /// keep it in place while drawing.
  void plan_frame(uint32_t frame, FramePlan* plan) const;

 private:
  Scene desc_;
  std::vector<FixedObject> objects_;
  Mat4 view_ = mat4_identity();
  Mat4 projection_ = mat4_identity();
};

/// Q16.16 and Q1.30 from double, nearest; the caller checks ranges.
int32_t to_q16(double v);
int32_t to_q30(double v);

}  // namespace fxr::scene

#endif  // FXR_SCENE_FIXED_SCENE_HPP
