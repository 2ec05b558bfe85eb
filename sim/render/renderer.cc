#include "sim/render/renderer.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include "sim/render/egl_context.h"
#include "sim/render/render_meshes.h"
#include "sim/render/render_shaders.h"

namespace nasgrasp {
namespace {

struct GpuMesh {
  GLuint vao = 0;
  GLuint vbo = 0;
  GLsizei vertex_count = 0;
};

GpuMesh Upload(const internal::VertexSoup& soup) {
  GpuMesh mesh;
  glGenVertexArrays(1, &mesh.vao);
  glGenBuffers(1, &mesh.vbo);
  glBindVertexArray(mesh.vao);
  glBindBuffer(GL_ARRAY_BUFFER, mesh.vbo);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(soup.size() * sizeof(float)), soup.data(),
               GL_STATIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float),
                        reinterpret_cast<void*>(3 * sizeof(float)));
  glBindVertexArray(0);
  mesh.vertex_count = static_cast<GLsizei>(soup.size() / 6);
  CheckGl("uploading a mesh");
  return mesh;
}

// sRGB -> linear light, for one channel in [0, 1].
double SrgbToLinear(double c) { return c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4); }

}  // namespace

struct Renderer::Gl {
  EglContext context;
  // The variants of the one program (sim/render/render_shaders.h), built when first used (the plain one
  // when the renderer is made); `shader` is the one in use.
  using Program = internal::ShaderProgram;
  std::map<int, Program> programs;  // by ShaderVariant::Key()
  Program* shader = nullptr;
  // What every program drawing in this pass gets: the lights, shadows on or off, sRGB.
  struct Pass {
    int number = 0;
    bool depth_only = false, look = false, shadows = false, srgb = false;
    Eigen::Vector3f light_weights = Eigen::Vector3f::Zero(), key_eye = Eigen::Vector3f::UnitZ();
  } pass;
  void Use(Program* program);
  Program* Variant(const internal::ShaderVariant& variant);
  Program* Plain() { return Variant({false, 0, pass.shadows}); }  // a depth-only pass has shadows off
  // The key light's shadow map: a depth texture rendered from the light, and its transform.
  static constexpr int kShadowSize = 512;  // 4 mm per texel over the 2 m square; 1024 halved the frame rate
  GLuint shadow_framebuffer = 0, shadow_texture = 0;
  Eigen::Matrix4d light_view_projection = Eigen::Matrix4d::Identity();
  GLuint framebuffer = 0;
  GLuint colour_buffer = 0, id_buffer = 0, depth_buffer = 0;
  GpuMesh box, cylinder, sphere;
  std::map<const TriangleMesh*, GpuMesh> meshes;
  // Keeps loaded meshes alive while their GPU copies are cached.
  std::vector<std::shared_ptr<const TriangleMesh>> mesh_owners;
  // Soft-body surfaces change every frame: one streaming buffer, refilled per body.
  GpuMesh dynamic;
  TriangleMesh surface;
  // Read-back scratch, reused frame to frame.
  std::vector<std::uint8_t> rgba;
  std::vector<float> depth;
  std::vector<std::uint16_t> ids;
  // This frame's camera: W -> GL eye, and the projection.
  Eigen::Matrix4d view = Eigen::Matrix4d::Identity(), projection = Eigen::Matrix4d::Identity();

  void BeginFrame(int w, int h);
  const GpuMesh& MeshOf(const ShapeDesc& shape, Eigen::Vector3d* scale);
  void SetColour(const Eigen::Vector4f& rgba, float alpha);
  void SetMaterial(const Material* material);
  void DrawShape(const ShapeDesc& shape, const Eigen::Matrix4d& X_WS, BodyId id, const Eigen::Vector4f& rgba,
                 float alpha);
  void DrawSoft(const World& world, const BodyInfo& body, const Eigen::Vector4f& rgba, float alpha);
  void DrawBodies(const World& world, const Appearance& appearance, bool transparent);
  void DrawRoom();
  void ReadBack(const CameraIntrinsics& k, RgbdFrame* frame);
};

Eigen::Matrix4d GlProjection(const CameraIntrinsics& k) {
  // C -> GL eye: (x, -y, -z). Pixel (u, v) centres map to window (u + 0.5, H - v - 0.5).
  const double w = k.width, h = k.height, n = k.near_m, f = k.far_m;
  Eigen::Matrix4d P = Eigen::Matrix4d::Zero();
  P(0, 0) = 2.0 * k.fx / w;
  P(0, 2) = 1.0 - (2.0 * k.cx + 1.0) / w;
  P(1, 1) = 2.0 * k.fy / h;
  P(1, 2) = (2.0 * k.cy + 1.0) / h - 1.0;
  P(2, 2) = -(f + n) / (f - n);
  P(2, 3) = -2.0 * f * n / (f - n);
  P(3, 2) = -1.0;
  return P;
}

double MetricDepth(double d, double near_m, double far_m) {
  if (d >= 1.0) return 0.0;
  return 2.0 * near_m * far_m / (far_m + near_m - (2.0 * d - 1.0) * (far_m - near_m));
}

Renderer::Renderer(const CameraIntrinsics& intrinsics)
    : intrinsics_(intrinsics), gl_(std::make_unique<Gl>()) {
  Gl& g = *gl_;
  g.shader = g.Variant({});
  glGenTextures(1, &g.shadow_texture);
  glBindTexture(GL_TEXTURE_2D, g.shadow_texture);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_DEPTH_COMPONENT32F, Gl::kShadowSize, Gl::kShadowSize, 0, GL_DEPTH_COMPONENT,
               GL_FLOAT, nullptr);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_MODE, GL_COMPARE_REF_TO_TEXTURE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_COMPARE_FUNC, GL_LEQUAL);
  glGenFramebuffers(1, &g.shadow_framebuffer);
  glBindFramebuffer(GL_FRAMEBUFFER, g.shadow_framebuffer);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_TEXTURE_2D, g.shadow_texture, 0);
  glDrawBuffer(GL_NONE);
  glReadBuffer(GL_NONE);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
    throw std::runtime_error("renderer shadow framebuffer is incomplete");
  }
  CheckGl("creating the shadow map");

  const int w = intrinsics.width, h = intrinsics.height;
  glGenFramebuffers(1, &g.framebuffer);
  glBindFramebuffer(GL_FRAMEBUFFER, g.framebuffer);
  auto make_buffer = [&](GLenum format, GLenum attachment) {
    GLuint buffer = 0;
    glGenRenderbuffers(1, &buffer);
    glBindRenderbuffer(GL_RENDERBUFFER, buffer);
    glRenderbufferStorage(GL_RENDERBUFFER, format, w, h);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, attachment, GL_RENDERBUFFER, buffer);
    return buffer;
  };
  // sRGB storage: a pass with sRGB output turns GL_FRAMEBUFFER_SRGB on and the stores encode (in
  // llvmpipe's blend stage, cheaper than a pow in the shader); off, the bytes are stored as drawn.
  g.colour_buffer = make_buffer(GL_SRGB8_ALPHA8, GL_COLOR_ATTACHMENT0);
  g.id_buffer = make_buffer(GL_R16UI, GL_COLOR_ATTACHMENT1);
  g.depth_buffer = make_buffer(GL_DEPTH_COMPONENT32F, GL_DEPTH_ATTACHMENT);
  const GLenum draw_buffers[] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1};
  glDrawBuffers(2, draw_buffers);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
    throw std::runtime_error("renderer framebuffer is incomplete");
  }
  CheckGl("creating the framebuffer");
  g.box = Upload(internal::UnitBox());
  g.cylinder = Upload(internal::UnitCylinder());
  g.sphere = Upload(internal::UnitSphere());
}

Renderer::~Renderer() {
  Gl& g = *gl_;
  g.context.MakeCurrent();
  auto free_mesh = [](GpuMesh& m) {
    glDeleteBuffers(1, &m.vbo);
    glDeleteVertexArrays(1, &m.vao);
  };
  free_mesh(g.box);
  free_mesh(g.cylinder);
  free_mesh(g.sphere);
  if (g.dynamic.vao != 0) free_mesh(g.dynamic);
  for (auto& [key, mesh] : g.meshes) free_mesh(mesh);
  const GLuint buffers[] = {g.colour_buffer, g.id_buffer, g.depth_buffer};
  glDeleteRenderbuffers(3, buffers);
  glDeleteFramebuffers(1, &g.framebuffer);
  glDeleteFramebuffers(1, &g.shadow_framebuffer);
  glDeleteTextures(1, &g.shadow_texture);
  for (auto& [key, program] : g.programs) glDeleteProgram(program.id);
}

std::string Renderer::description() const {
  return gl_->context.renderer() + ", OpenGL " + gl_->context.gl_version() + ", EGL " +
         gl_->context.platform();
}

RgbdFrame Renderer::Render(const World& world, const Eigen::Isometry3d& X_WC, const Appearance& appearance) {
  RgbdFrame frame;
  RenderInto(world, X_WC, &frame, appearance);
  return frame;
}

void Renderer::Gl::BeginFrame(int w, int h) {
  context.MakeCurrent();
  glBindFramebuffer(GL_FRAMEBUFFER, framebuffer);
  glViewport(0, 0, w, h);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDisable(GL_CULL_FACE);
  const GLfloat background[] = {0.82f, 0.84f, 0.86f, 1.0f};
  const GLuint no_body[] = {0, 0, 0, 0};
  const GLfloat far_depth = 1.0f;
  glClearBufferfv(GL_COLOR, 0, background);
  glClearBufferuiv(GL_COLOR, 1, no_body);
  glClearBufferfv(GL_DEPTH, 0, &far_depth);
}

void Renderer::Gl::Use(Program* program) {
  if (program != shader) glUseProgram(program->id);
  shader = program;
  if (program->pass == pass.number) return;
  program->pass = pass.number;
  glUniform3fv(program->light_location, 1, pass.light_weights.data());
  glUniform3fv(program->key_location, 1, pass.key_eye.data());
}

Renderer::Gl::Program* Renderer::Gl::Variant(const internal::ShaderVariant& variant) {
  auto found = programs.find(variant.Key());
  if (found == programs.end()) {
    found = programs.emplace(variant.Key(), Program{}).first;
    found->second.Build(variant);
    if (shader != nullptr) glUseProgram(shader->id);  // Build left its own program in use
  }
  return &found->second;
}

// The unit mesh of a primitive (with the scale that sizes it) or the cached upload of a mesh.
const GpuMesh& Renderer::Gl::MeshOf(const ShapeDesc& shape, Eigen::Vector3d* scale) {
  *scale = Eigen::Vector3d::Ones();
  switch (shape.kind) {
    case ShapeDesc::Kind::kBox:
      *scale = shape.box_size;
      return box;
    case ShapeDesc::Kind::kCylinder:
      *scale = Eigen::Vector3d(shape.radius, shape.radius, shape.length);
      return cylinder;
    case ShapeDesc::Kind::kSphere:
      *scale = Eigen::Vector3d::Constant(shape.radius);
      return sphere;
    case ShapeDesc::Kind::kMesh:
      break;
  }
  auto found = meshes.find(shape.mesh.get());
  if (found == meshes.end()) {
    found = meshes.emplace(shape.mesh.get(), Upload(internal::FlatShaded(*shape.mesh))).first;
    mesh_owners.push_back(shape.mesh);
  }
  return found->second;
}

void Renderer::Gl::DrawShape(const ShapeDesc& shape, const Eigen::Matrix4d& X_WS, BodyId id,
                             const Eigen::Vector4f& rgba, float alpha) {
  Eigen::Vector3d scale;
  const GpuMesh& mesh = MeshOf(shape, &scale);
  const Eigen::Matrix4d model = X_WS * Eigen::Vector4d(scale.x(), scale.y(), scale.z(), 1.0).asDiagonal();
  const Eigen::Matrix4f mvp = (projection * view * model).cast<float>();
  const Eigen::Matrix3d model_view = (view * model).topLeftCorner<3, 3>();
  const Eigen::Matrix3f normal_to_eye = model_view.inverse().transpose().cast<float>();
  const Eigen::Matrix4f light_mvp = (light_view_projection * model).cast<float>();
  const Eigen::Matrix4f model_view4 = (view * model).cast<float>();
  glUniformMatrix4fv(shader->mvp_location, 1, GL_FALSE, mvp.data());
  glUniformMatrix4fv(shader->light_mvp_location, 1, GL_FALSE, light_mvp.data());
  glUniformMatrix4fv(shader->model_view_location, 1, GL_FALSE, model_view4.data());
  glUniformMatrix3fv(shader->normal_location, 1, GL_FALSE, normal_to_eye.data());
  glUniform3f(shader->local_scale_location, static_cast<float>(scale.x()), static_cast<float>(scale.y()),
              static_cast<float>(scale.z()));
  SetColour(rgba, alpha);
  glUniform1ui(shader->id_location, static_cast<GLuint>(id.value));
  glBindVertexArray(mesh.vao);
  glDrawArrays(GL_TRIANGLES, 0, mesh.vertex_count);
}

void Renderer::Gl::DrawSoft(const World& world, const BodyInfo& body, const Eigen::Vector4f& rgba, float alpha) {
  world.SoftBodySurface(body.id, &surface);  // in W
  const internal::VertexSoup soup = internal::FlatShaded(surface);
  if (dynamic.vao == 0) {
    glGenVertexArrays(1, &dynamic.vao);
    glGenBuffers(1, &dynamic.vbo);
    glBindVertexArray(dynamic.vao);
    glBindBuffer(GL_ARRAY_BUFFER, dynamic.vbo);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), reinterpret_cast<void*>(3 * sizeof(float)));
  }
  glBindVertexArray(dynamic.vao);
  glBindBuffer(GL_ARRAY_BUFFER, dynamic.vbo);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(soup.size() * sizeof(float)), soup.data(), GL_STREAM_DRAW);
  const Eigen::Matrix4f mvp = (projection * view).cast<float>();
  const Eigen::Matrix4f light_mvp = light_view_projection.cast<float>();
  const Eigen::Matrix3f normal_to_eye = view.topLeftCorner<3, 3>().cast<float>();
  const Eigen::Matrix4f model_view4 = view.cast<float>();
  glUniformMatrix4fv(shader->mvp_location, 1, GL_FALSE, mvp.data());
  glUniformMatrix4fv(shader->light_mvp_location, 1, GL_FALSE, light_mvp.data());
  glUniformMatrix4fv(shader->model_view_location, 1, GL_FALSE, model_view4.data());
  glUniformMatrix3fv(shader->normal_location, 1, GL_FALSE, normal_to_eye.data());
  glUniform3f(shader->local_scale_location, 1.0f, 1.0f, 1.0f);  // the surface is given in W
  SetColour(rgba, alpha);
  glUniform1ui(shader->id_location, static_cast<GLuint>(body.id.value));
  glDrawArrays(GL_TRIANGLES, 0, static_cast<GLsizei>(soup.size() / 6));
}

void Renderer::Gl::DrawBodies(const World& world, const Appearance& appearance, bool transparent) {
  const float alpha = transparent ? 0.35f : 1.0f;
  for (const BodyInfo& body : world.bodies()) {
    if (appearance.transparent.count(body.id) != (transparent ? 1u : 0u)) continue;
    const auto override_colour = appearance.colors.find(body.id);
    auto colour = [&](const ShapeDesc* shape) -> Eigen::Vector4f {
      if (override_colour != appearance.colors.end()) return override_colour->second;
      return shape != nullptr ? shape->rgba : Eigen::Vector4f(0.9f, 0.8f, 0.3f, 1.0f);
    };
    const auto material = appearance.materials.find(body.id);
    SetMaterial(material == appearance.materials.end() ? nullptr : &material->second);
    if (body.soft) {
      DrawSoft(world, body, colour(body.visuals.empty() ? nullptr : &body.visuals[0]), alpha);
      continue;
    }
    const Eigen::Matrix4d X_WB = world.BodyPose(body).matrix();
    for (const ShapeDesc& shape : body.visuals) {
      DrawShape(shape, X_WB * shape.X_LS.matrix(), body.id, colour(&shape), alpha);
    }
  }
  SetMaterial(nullptr);
}

void Renderer::Gl::SetColour(const Eigen::Vector4f& rgba, float alpha) {
  Eigen::Vector3f c = rgba.head<3>();
  if (pass.srgb) c = c.unaryExpr([](float x) { return static_cast<float>(SrgbToLinear(x)); });
  glUniform4f(shader->colour_location, c[0], c[1], c[2], alpha);
}

void Renderer::Gl::SetMaterial(const Material* m) {
  if (pass.depth_only || !pass.look) return;  // the plain program draws it
  const Material plain_material;
  if (m == nullptr) m = &plain_material;
  Use(Variant({true, static_cast<int>(m->pattern), pass.shadows, m->specular > 0.0}));
  const Eigen::Vector3d second = pass.srgb ? Eigen::Vector3d(m->second.unaryExpr(&SrgbToLinear)) : m->second;
  glUniform3f(shader->second_location, static_cast<float>(second.x()), static_cast<float>(second.y()),
              static_cast<float>(second.z()));
  glUniform1f(shader->pattern_scale_location, static_cast<float>(m->scale_m));
  glUniform1f(shader->specular_location, static_cast<float>(m->specular));
  glUniform1f(shader->shininess_location, static_cast<float>(m->shininess));
}

void Renderer::Gl::DrawRoom() {
  // Slabs in W around the workspace centre (0.5, 0): the floor, then four walls 1.5 m away.
  constexpr double kFloor_m = -0.75, kWall_m = 1.5, kHeight_m = 2.5, kThick_m = 0.05;
  struct Slab {
    Eigen::Vector3d centre, size;
    Eigen::Vector4f rgba;
  };
  const Eigen::Vector4f floor_colour(0.45f, 0.42f, 0.40f, 1.0f), wall_colour(0.86f, 0.86f, 0.84f, 1.0f);
  const double mid = kFloor_m + 0.5 * kHeight_m;
  const Slab slabs[] = {
      {{0.5, 0.0, kFloor_m - 0.5 * kThick_m}, {2 * kWall_m, 2 * kWall_m, kThick_m}, floor_colour},
      {{0.5 + kWall_m, 0.0, mid}, {kThick_m, 2 * kWall_m, kHeight_m}, wall_colour},
      {{0.5 - kWall_m, 0.0, mid}, {kThick_m, 2 * kWall_m, kHeight_m}, wall_colour},
      {{0.5, kWall_m, mid}, {2 * kWall_m, kThick_m, kHeight_m}, wall_colour},
      {{0.5, -kWall_m, mid}, {2 * kWall_m, kThick_m, kHeight_m}, wall_colour},
  };
  for (const Slab& slab : slabs) {
    ShapeDesc box;
    box.kind = ShapeDesc::Kind::kBox;
    box.box_size = slab.size;
    Eigen::Matrix4d X_WS = Eigen::Matrix4d::Identity();
    X_WS.topRightCorner<3, 1>() = slab.centre;
    DrawShape(box, X_WS, BodyId{0}, slab.rgba, 1.0f);
  }
}

void Renderer::Gl::ReadBack(const CameraIntrinsics& k, RgbdFrame* frame) {
  const int w = k.width, h = k.height;
  frame->width = w;
  frame->height = h;
  const std::size_t n = static_cast<std::size_t>(w) * h;
  rgba.resize(n * 4);
  depth.resize(n);
  ids.resize(n);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadBuffer(GL_COLOR_ATTACHMENT0);
  glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, rgba.data());
  glReadBuffer(GL_COLOR_ATTACHMENT1);
  glReadPixels(0, 0, w, h, GL_RED_INTEGER, GL_UNSIGNED_SHORT, ids.data());
  glReadPixels(0, 0, w, h, GL_DEPTH_COMPONENT, GL_FLOAT, depth.data());
  CheckGl("reading the frame back");
  frame->rgb.resize(n * 3);
  frame->depth.resize(n);
  frame->mask.resize(n);
  // Row by row, GL's bottom-up rows flipped; one simple loop per buffer, so each vectorises.
  for (int v = 0; v < h; ++v) {
    const std::size_t gl_row = static_cast<std::size_t>(h - 1 - v) * w, row = static_cast<std::size_t>(v) * w;
    const std::uint8_t* src_rgba = rgba.data() + gl_row * 4;
    std::uint8_t* dst_rgb = frame->rgb.data() + row * 3;
    for (int u = 0; u < w; ++u) {
      for (int c = 0; c < 3; ++c) dst_rgb[u * 3 + c] = src_rgba[u * 4 + c];
    }
    const float* src_depth = depth.data() + gl_row;
    float* dst_depth = frame->depth.data() + row;
    for (int u = 0; u < w; ++u) dst_depth[u] = static_cast<float>(MetricDepth(src_depth[u], k.near_m, k.far_m));
    std::copy_n(ids.data() + gl_row, w, frame->mask.data() + row);
  }
}

std::set<int> Appearance::TransparentMaskIds() const {
  std::set<int> ids;
  for (const BodyId id : transparent) ids.insert(id.value);
  return ids;
}

// The key light's view (looking along -key_W at the workspace centre) and an orthographic
// projection over the 2 m square around it, in GL's eye convention.
Eigen::Matrix4d LightViewProjection(const Eigen::Vector3d& key_W, const Eigen::Matrix4d& C_to_eye) {
  constexpr double kHalf_m = 1.0, kNear_m = 0.1, kFar_m = 6.0, kDistance_m = 3.0;
  const Eigen::Vector3d centre(0.5, 0.0, 0.0), toward = key_W.normalized();
  const Eigen::Vector3d up = std::abs(toward.z()) > 0.9 ? Eigen::Vector3d::UnitX() : Eigen::Vector3d::UnitZ();
  const Eigen::Isometry3d X_WL = CameraConfig::LookAt(centre + kDistance_m * toward, centre, up);
  Eigen::Matrix4d P = Eigen::Matrix4d::Identity();
  P(0, 0) = P(1, 1) = 1.0 / kHalf_m;
  P(2, 2) = -2.0 / (kFar_m - kNear_m);
  P(2, 3) = -(kFar_m + kNear_m) / (kFar_m - kNear_m);
  return P * C_to_eye * X_WL.inverse().matrix();
}

void Renderer::RenderInto(const World& world, const Eigen::Isometry3d& X_WC, RgbdFrame* out,
                          const Appearance& appearance) {
  Gl& g = *gl_;
  Eigen::Matrix4d C_to_eye = Eigen::Matrix4d::Identity();
  C_to_eye(1, 1) = -1.0;
  C_to_eye(2, 2) = -1.0;
  g.context.MakeCurrent();
  if (lighting_.shadows) {  // the shadow pass: depth only, from the key light, the plain program
    g.pass = Gl::Pass{g.pass.number + 1, true};
    g.Use(g.Plain());
    g.light_view_projection = LightViewProjection(lighting_.key_direction_W, C_to_eye);
    glBindFramebuffer(GL_FRAMEBUFFER, g.shadow_framebuffer);
    glViewport(0, 0, Gl::kShadowSize, Gl::kShadowSize);
    glEnable(GL_DEPTH_TEST);
    glClear(GL_DEPTH_BUFFER_BIT);
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(2.0f, 4.0f);
    g.view = Eigen::Matrix4d::Identity();
    g.projection = g.light_view_projection;
    g.DrawBodies(world, appearance, false);
    glDisable(GL_POLYGON_OFFSET_FILL);
    CheckGl("drawing the shadow map");
  }
  g.BeginFrame(intrinsics_.width, intrinsics_.height);
  g.view = C_to_eye * X_WC.inverse().matrix();
  g.projection = GlProjection(intrinsics_);
  // The main pass: the look's programs when this frame asks for the look (sRGB or a material),
  // else the plain one throughout (about 3x cheaper on llvmpipe).
  Gl::Pass& pass = g.pass;
  pass = Gl::Pass{pass.number + 1, false, lighting_.srgb || !appearance.materials.empty(), lighting_.shadows,
                  lighting_.srgb};
  pass.light_weights = Eigen::Vector3d(lighting_.ambient, lighting_.head, lighting_.key).cast<float>();
  pass.key_eye = Eigen::Vector3d(lighting_.key_direction_C.x(), -lighting_.key_direction_C.y(),
                                 -lighting_.key_direction_C.z()).cast<float>();
  if (lighting_.shadows) {
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, g.shadow_texture);
    pass.key_eye = (g.view.topLeftCorner<3, 3>() * lighting_.key_direction_W.normalized()).cast<float>();
  }
  if (pass.srgb) glEnable(GL_FRAMEBUFFER_SRGB);  // after the clear: the background stays as given
  g.Use(g.Plain());
  g.DrawBodies(world, appearance, false);
  if (appearance.room) g.DrawRoom();
  // Transparent pass: the colour blends, the mask names the transparent body, the depth buffer
  // keeps what lies behind it (the sensor model may turn those pixels into holes instead).
  glEnable(GL_BLEND);
  glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
  glDepthMask(GL_FALSE);
  g.DrawBodies(world, appearance, true);
  glDepthMask(GL_TRUE);
  glDisable(GL_BLEND);
  glDisable(GL_FRAMEBUFFER_SRGB);  // the read-back takes the stored bytes
  glBindVertexArray(0);
  CheckGl("drawing the scene");
  g.ReadBack(intrinsics_, out);
  if (lighting_.ambient_occlusion > 0.0) {
    ApplyAmbientOcclusion(lighting_.ambient_occlusion, intrinsics_.fx, out->width, out->height, out->depth, &out->rgb);
  }
}

}  // namespace nasgrasp
