// ViewModelScene: load (a file that does not load is an error: the model is the point), pick the clip, frame
// the posed bounds, and render each frame through passes::Renderer with the model's GPU-skinned drawer and a
// ground disc.
#include "app/view_model_scene.h"

#include "app/flag_rules.h"
#include "io/message_text.h"

#include "astronaut/cpu_skinning.h"
#include "astronaut/gltf_model.h"
#include "astronaut/gpu/astronaut_renderer.h"
#include "astronaut/gpu/ground_disc.h"

#include <cmath>
#include <stdexcept>

namespace terranaut::app {

namespace {
constexpr float kFovY = 0.7853982f;                                         // 45 degrees
const glm::vec3 kTowardSun = glm::normalize(glm::vec3(0.45f, 0.8f, 0.65f)); // front-right, high

passes::DebugView toPasses(DebugView v) {
  return static_cast<passes::DebugView>(static_cast<int>(v));
}
static_assert(static_cast<int>(DebugView::Motion) == static_cast<int>(passes::DebugView::Motion));

astronaut::ArmatureFix toArmatureFix(AstronautFix f) {
  return f == AstronautFix::Fbx2Gltf ? astronaut::ArmatureFix::Fbx2Gltf : astronaut::ArmatureFix::None;
}
} // namespace

ModelFraming frameBounds(glm::vec3 boundsMin, glm::vec3 boundsMax, float fovY, float aspect) {
  ModelFraming f;
  f.boundsMin = boundsMin;
  f.boundsMax = boundsMax;
  f.target = 0.5f * (boundsMin + boundsMax);
  const float radius = std::max(0.5f * glm::length(boundsMax - boundsMin), 1e-3f);
  // The sphere must fit the narrower of the two fields of view, with a small margin.
  const float halfFov = std::min(0.5f * fovY, std::atan(std::tan(0.5f * fovY) * std::max(aspect, 1e-3f)));
  const float distance = 1.08f * radius / std::sin(halfFov);
  const glm::vec3 dir = glm::normalize(glm::vec3(0.75f, 0.35f, 1.0f)); // front-right, a little above
  f.eye = f.target + dir * distance;
  f.nearPlane = distance * 0.05f; // reverse-Z keeps precision; the ground disc reaches toward the camera
  return f;
}

int resolveClip(const astronaut::Model& model, const std::string& clip, const std::string& file) {
  if (clip.empty())
    return model.clips.empty() ? -1 : 0;
  const int found = model.findClip(clip);
  if (found >= 0)
    return found;
  // Playing clip 0 instead (as this did before) renders a picture of something the user did not ask for.
  const std::string shownFile = "'" + io::printable(file) + "'";
  if (model.clips.empty())
    throw UsageError("--clip " + io::quoteToken(clip) + ": " + shownFile + " has no animation clips");
  constexpr std::size_t kListed = 16; // names come from the file: the line stays bounded
  std::string names;
  for (std::size_t i = 0; i < model.clips.size() && i < kListed; ++i)
    names += (i ? ", " : "") + io::quoteToken(model.clips[i].name);
  if (model.clips.size() > kListed)
    names += ", ... (" + std::to_string(model.clips.size()) + " in all)";
  throw UsageError("--clip " + io::quoteToken(clip) + ": no such clip in " + shownFile + "; it has " + names);
}

ViewModelScene::ViewModelScene(const SceneContext& ctx) : options_(ctx.options), size_(ctx.size) {
  astronaut::LoadOptions lo;
  lo.armatureFix = toArmatureFix(options_.astronautFix);
  // Unlike --astronaut (where the game goes on with the built-in figure), the viewer has nothing to
  // show without the file: runApp turns this into one error line and exit 3, before any output.
  std::string loadError;
  auto m = astronaut::tryLoadModel(options_.viewModel, lo, &loadError);
  if (!m)
    throw std::runtime_error("--view-model: " + loadError);
  model_ = std::move(*m);
  clip_ = resolveClip(model_, options_.clip, options_.viewModel);

  // Frame the pose the first frame shows, so a file whose bind pose differs from its animated pose
  // (root matrices, armature fixes) is still centred.
  const astronaut::Pose pose = clip_ >= 0 ? astronaut::sampleClip(model_, model_.clips[std::size_t(clip_)],
                                                                  animationTime(), astronaut::Wrap::Loop)
                                          : astronaut::restPose(model_);
  const astronaut::SkinnedMesh posed = astronaut::skinModel(model_, pose);
  glm::vec3 lo3(0.0f), hi3(0.0f);
  if (!posed.positions.empty()) {
    lo3 = hi3 = glm::vec3(posed.positions[0]);
    for (const glm::vec4& p : posed.positions) {
      lo3 = glm::min(lo3, glm::vec3(p));
      hi3 = glm::max(hi3, glm::vec3(p));
    }
  }
  const float aspect = float(std::max(1, size_.x)) / float(std::max(1, size_.y));
  framing_ = frameBounds(lo3, hi3, kFovY, aspect);

  passes::RendererOptions ro;
  const float viewDistance = glm::length(framing_.eye - framing_.target);
  ro.cascades.shadowDistance = viewDistance * 2.5f;
  ro.cascades.casterMargin = std::max(ro.cascades.casterMargin, viewDistance * 2.0f);
  renderer_ = std::make_unique<passes::Renderer>(ctx.shaders, size_, ro);
  drawer_ = std::make_unique<astronaut::gpu::AstronautRenderer>(model_, ctx.shaders, "Astronaut");
  const float radius = 0.5f * glm::length(hi3 - lo3);
  ground_ = std::make_unique<astronaut::gpu::GroundDisc>(
      ctx.shaders, glm::vec3(framing_.target.x, lo3.y, framing_.target.z), std::max(radius * 2.5f, 1e-3f));
  renderer_->addGeometry(drawer_.get());
  renderer_->addGeometry(ground_.get());
}

ViewModelScene::~ViewModelScene() {
  // The renderer holds raw drawer pointers: drop it first.
  renderer_.reset();
}

float ViewModelScene::animationTime() const {
  return options_.time ? *options_.time : static_cast<float>(simTime_);
}

void ViewModelScene::step(const platform::InputState& /*input*/, double dt) {
  simTime_ += dt;
}

passes::FrameInputs ViewModelScene::frameInputs() const {
  passes::FrameInputs in;
  in.camera.position = framing_.eye;
  in.camera.forward = glm::normalize(framing_.target - framing_.eye);
  in.camera.up = glm::vec3(0.0f, 1.0f, 0.0f);
  in.camera.fovY = kFovY;
  in.camera.nearPlane = framing_.nearPlane;
  in.towardSun = kTowardSun;
  in.autoExposure = false; // a viewer frame must not depend on adaptation history
  in.fixedExposure = 1.2f;
  in.clouds = false;
  in.taa = false;
  in.view = toPasses(options_.view);
  in.time = static_cast<float>(simTime_);
  in.frame = frame_;
  return in;
}

void ViewModelScene::render(glm::ivec2 size) {
  if (size.x > 0 && size.y > 0 && size != renderer_->size()) {
    renderer_->resize(size);
    framing_ = frameBounds(framing_.boundsMin, framing_.boundsMax, kFovY, float(size.x) / float(size.y));
  }
  const astronaut::Pose pose = clip_ >= 0 ? astronaut::sampleClip(model_, model_.clips[std::size_t(clip_)],
                                                                  animationTime(), astronaut::Wrap::Loop)
                                          : astronaut::restPose(model_);
  drawer_->setPose(pose, glm::mat4(1.0f));
  renderer_->render(frameInputs());
  ++frame_;
}

unsigned ViewModelScene::outputTexture() const {
  return renderer_->outputTexture();
}

void ViewModelScene::dumpState(nlohmann::json& j) const {
  j["scene"] = "view-model";
  j["file"] = options_.viewModel;
  j["clip"] = clip_ >= 0 ? model_.clips[std::size_t(clip_)].name : std::string();
  j["time"] = animationTime();
  j["vertices"] = model_.positions.size();
  j["triangles"] = model_.triangleCount();
  j["boundsMin"] = {framing_.boundsMin.x, framing_.boundsMin.y, framing_.boundsMin.z};
  j["boundsMax"] = {framing_.boundsMax.x, framing_.boundsMax.y, framing_.boundsMax.z};
}

std::unique_ptr<Scene> makeViewModelScene(const SceneContext& ctx) {
  return std::make_unique<ViewModelScene>(ctx);
}

} // namespace terranaut::app
