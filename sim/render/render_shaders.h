#pragma once
// The renderer's GLSL programs (sim/render/renderer.cc), all from one source. Shading: colour x
// (ambient + head x |n.z| + key x |n . key| x lit), two-sided, plus optional Blinn-Phong
// highlights and a procedural material pattern (sim/render/render_look.h); with sRGB output the colours
// are read as sRGB (decoded on the CPU), shaded in linear light and encoded again.

#define GL_GLEXT_PROTOTYPES
#include <GL/gl.h>
#include <GL/glext.h>

namespace nasgrasp::internal {

/// Which variant of the program: the look's shading, Material::Pattern's number, shadows from
/// the key light's map, the look's highlights. Each is compiled in or out, never switched by a
/// uniform: llvmpipe runs the code a uniform switches off (the shadow taps cost the plain frames
/// 2.7x; the highlights a matte textured frame 11 %, measured).
struct ShaderVariant {
  bool look = false;
  int pattern = 0;
  bool shadows = false;
  bool highlights = false;  ///< Blinn-Phong terms (a material with specular > 0); look only
  int Key() const { return ((pattern * 2 + (look ? 1 : 0)) * 2 + (shadows ? 1 : 0)) * 2 + (highlights ? 1 : 0); }
};

/// One compiled variant of the renderer's program (render_shaders.cc) and its uniforms'
/// locations (-1 where the variant has none).
struct ShaderProgram {
  GLuint id = 0;
  GLint mvp_location = -1, normal_location = -1, colour_location = -1, id_location = -1;
  GLint light_location = -1, key_location = -1, light_mvp_location = -1;
  GLint model_view_location = -1, local_scale_location = -1, second_location = -1;
  GLint pattern_scale_location = -1, specular_location = -1, shininess_location = -1;
  int pass = -1;  ///< the renderer's pass whose uniforms it holds
  /// Compiles and links the variant and leaves it in use.
  /// @throws std::runtime_error with the compiler's log.
  void Build(const ShaderVariant& variant);
};

}  // namespace nasgrasp::internal
