// PlanetGpu: dirty-row density upload, the march/write-indirect graph passes, the fence-polled count
// readback and the vertex-pulled indirect draws.
#include "planet/planet_gpu.h"

#include "gl/debug_output.h"
#include "gl/readback.h"
#include "passes/render_data.h"
#include "planet/mc_tables.h"
#include "planet/planet_density.h"

#include <glm/gtc/type_ptr.hpp>

#include <chrono>
#include <stdexcept>
#include <string>

namespace terranaut::planet {

namespace {

gl::Buffer makeBuffer(std::size_t bytes, const void* data, const char* label, GLbitfield flags = GL_DYNAMIC_STORAGE_BIT) {
  return gl::Buffer(gl::BufferDesc{bytes, flags, data, label});
}

std::size_t checkedGrid(int n) {
  if (n < PlanetDensity::kMinGrid || n > PlanetDensity::kMaxGrid)
    throw std::invalid_argument("PlanetGpu: grid " + std::to_string(n) + " outside [" +
                                std::to_string(PlanetDensity::kMinGrid) + ", " +
                                std::to_string(PlanetDensity::kMaxGrid) + "]");
  return static_cast<std::size_t>(n);
}

// The renderer's view block owns uniform binding 0 for the whole frame; the march params borrow it
// for one dispatch and hand it back.
class ParamsBinding {
public:
  explicit ParamsBinding(GLuint params) {
    glGetIntegeri_v(GL_UNIFORM_BUFFER_BINDING, gpu::kParamsBinding, &previous_);
    glBindBufferBase(GL_UNIFORM_BUFFER, gpu::kParamsBinding, params);
  }
  ~ParamsBinding() { glBindBufferBase(GL_UNIFORM_BUFFER, gpu::kParamsBinding, static_cast<GLuint>(previous_)); }
  ParamsBinding(const ParamsBinding&) = delete;
  ParamsBinding& operator=(const ParamsBinding&) = delete;

private:
  GLint previous_ = 0;
};

} // namespace

std::size_t PlanetGpu::autoMaxVertices(int n) {
  const std::size_t cells = static_cast<std::size_t>(n - 1);
  return 6u * 3u * cells * cells * 4u;
}

PlanetGpu::PlanetGpu(const gl::ShaderLoader& loader, int n, std::size_t maxVertices, std::size_t guardVertices)
    : n_(n), maxVertices_(maxVertices ? maxVertices : autoMaxVertices(n)), guardVertices_(guardVertices),
      march_(gl::Program::compute(loader, "planet/march.comp.glsl")),
      writeIndirect_(gl::Program::compute(loader, "planet/write_indirect.comp.glsl")),
      gbuffer_(gl::Program::graphics(loader, "planet/terrain_gbuffer.vert.glsl", "planet/terrain_gbuffer.frag.glsl")),
      shadow_(gl::Program::graphics(loader, "planet/terrain_shadow.vert.glsl", "gbuffer/depth_only.frag.glsl")),
      emptyVao_("planet.emptyVao") {
  const std::size_t side = checkedGrid(n);
  if (maxVertices_ > 0xFFFFFFF0u) throw std::invalid_argument("PlanetGpu: maxVertices exceeds the 32-bit counter");
  const PlanetDensity probe(n); // only for the volume's origin and cell size, which depend on n alone
  const gpu::MarchParams params =
      gpu::makeMarchParams(n, probe.origin(), probe.cellSize(), static_cast<std::uint32_t>(maxVertices_));
  const gpu::DrawArraysIndirectCommand empty{0, 1, 0, 0}; // draws nothing until the first march lands

  density_ = makeBuffer(side * side * side * sizeof(float), nullptr, "planet.density");
  edgeTable_ = makeBuffer(sizeof(kEdgeTable), kEdgeTable.data(), "planet.edgeTable", 0);
  triTable_ = makeBuffer(sizeof(kTriangleTable), kTriangleTable.data(), "planet.triTable", 0);
  params_ = makeBuffer(sizeof(params), &params, "planet.marchParams", 0);
  vertices_ = makeBuffer((maxVertices_ + guardVertices_) * sizeof(MeshVertex), nullptr, "planet.vertices");
  counter_ = makeBuffer(sizeof(std::uint32_t), nullptr, "planet.counter");
  indirect_ = makeBuffer(sizeof(empty), &empty, "planet.indirect");
  readback_ = makeBuffer(sizeof(empty), &empty, "planet.countReadback", GL_CLIENT_STORAGE_BIT);
}

void PlanetGpu::sync(PlanetDensity& density) {
  if (density.size() != n_)
    throw std::invalid_argument("PlanetGpu::sync: density grid " + std::to_string(density.size()) +
                                " != mirror grid " + std::to_string(n_));
  pollReadback();
  lastUpload_ = {};
  if (!uploadedOnce_ || density.isDirty()) {
    uploadDirty(density, !uploadedOnce_);
    uploadedOnce_ = true;
    density.clearDirty();
    marchScheduled_ = true;
  }
}

void PlanetGpu::uploadDirty(const PlanetDensity& density, bool everything) {
  const std::size_t n = static_cast<std::size_t>(n_);
  const DirtyBox box = everything ? DirtyBox{glm::ivec3(0), glm::ivec3(n_)} : density.dirty();
  const glm::ivec3 lo = glm::clamp(box.min, glm::ivec3(0), glm::ivec3(n_));
  const glm::ivec3 hi = glm::clamp(box.max, glm::ivec3(0), glm::ivec3(n_));
  if (glm::any(glm::lessThanEqual(hi, lo))) return;
  const float* data = density.data().data();
  auto upload = [&](std::size_t first, std::size_t count) {
    glNamedBufferSubData(density_.id(), static_cast<GLintptr>(first * sizeof(float)),
                         static_cast<GLsizeiptr>(count * sizeof(float)), data + first);
    lastUpload_.bytes += count * sizeof(float);
    ++lastUpload_.ranges;
  };
  const std::size_t y0 = static_cast<std::size_t>(lo.y), y1 = static_cast<std::size_t>(hi.y);
  const std::size_t z0 = static_cast<std::size_t>(lo.z), z1 = static_cast<std::size_t>(hi.z);
  if (y0 == 0 && y1 == n) { // whole slabs are contiguous: one range for the z-run
    upload(z0 * n * n, (z1 - z0) * n * n);
    return;
  }
  for (std::size_t z = z0; z < z1; ++z) upload(n * (y0 + n * z), n * (y1 - y0));
}

void PlanetGpu::addMarchPass(render_graph::RenderGraph& graph) {
  namespace rg = render_graph;
  if (!marchScheduled_) return;
  marchScheduled_ = false;
  ++marchCount_;

  auto* handles = graph.blackboard().tryGet<passes::GeometryBufferHandles>();
  passes::GeometryBufferHandles::Entry* entry = handles ? handles->find(this) : nullptr;
  rg::BufferHandle vertices = entry && entry->vertices.valid()
                                  ? entry->vertices
                                  : graph.importBuffer("Planet.vertices", {vertices_.size()}, vertices_.id());
  rg::BufferHandle indirect = entry && entry->indirect.valid()
                                  ? entry->indirect
                                  : graph.importBuffer("Planet.indirect", {indirect_.size()}, indirect_.id());
  addMarchPasses(graph, vertices, indirect);
  if (entry) {
    entry->vertices = vertices;
    entry->indirect = indirect;
  }
}

void PlanetGpu::addGpuUpdate(render_graph::RenderGraph& graph, passes::DrawerBufferHandles& handles) {
  if (!marchScheduled_)
    return;
  marchScheduled_ = false;
  ++marchCount_;
  addMarchPasses(graph, handles.vertices, handles.indirect);
}

// March, indirect command and the count copy for the HUD. The counter is reset by a buffer update
// and then bumped by atomics in the same pass; the graph orders both after last frame's accesses.
void PlanetGpu::addMarchPasses(render_graph::RenderGraph& graph, render_graph::BufferHandle& vertices,
                               render_graph::BufferHandle& indirect) {
  namespace rg = render_graph;
  rg::BufferHandle counter = graph.importBuffer("Planet.counter", {counter_.size()}, counter_.id());
  rg::BufferHandle readback = graph.importBuffer("Planet.countReadback", {readback_.size()}, readback_.id());
  struct MarchData {
    rg::BufferHandle counter, vertices;
  };
  const MarchData& m = graph.addPass<MarchData>(
      "PlanetMC.march",
      [&](rg::PassBuilder& b, MarchData& d) {
        d.counter = b.write(b.write(counter, rg::Usage::TransferWrite), rg::Usage::SsboWrite);
        d.vertices = b.write(vertices, rg::Usage::SsboWrite);
        b.sideEffect();
      },
      [this](const MarchData& d, rg::PassResources& res) {
        recordMarch(res.buffer(d.counter), res.buffer(d.vertices));
      });

  struct IndirectData {
    rg::BufferHandle counter, indirect;
  };
  const IndirectData& w = graph.addPass<IndirectData>(
      "PlanetMC.writeIndirect",
      [&](rg::PassBuilder& b, IndirectData& d) {
        d.counter = b.read(m.counter, rg::Usage::SsboRead);
        d.indirect = b.write(indirect, rg::Usage::SsboWrite);
        b.sideEffect();
      },
      [this](const IndirectData& d, rg::PassResources& res) {
        writeIndirect_.use();
        const ParamsBinding bound(params_.id());
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, gpu::kCounterBinding, res.buffer(d.counter));
        glBindBufferBase(GL_SHADER_STORAGE_BUFFER, gpu::kIndirectBinding, res.buffer(d.indirect));
        glDispatchCompute(1, 1, 1);
      });

  struct CopyData {
    rg::BufferHandle indirect, readback;
  };
  graph.addPass<CopyData>(
      "PlanetMC.countCopy",
      [&](rg::PassBuilder& b, CopyData& d) {
        d.indirect = b.read(w.indirect, rg::Usage::TransferRead);
        d.readback = b.write(readback, rg::Usage::TransferWrite);
        b.sideEffect();
      },
      [this](const CopyData& d, rg::PassResources& res) {
        // The count goes to a small buffer the host reads once the fence says the copy is done.
        glCopyNamedBufferSubData(res.buffer(d.indirect), res.buffer(d.readback), 0, 0,
                                 sizeof(gpu::DrawArraysIndirectCommand));
        readbackFence_ = gl::Fence::insert();
        readbackPending_ = true;
      });
  vertices = m.vertices;
  indirect = w.indirect;
}

void PlanetGpu::recordMarch(GLuint counter, GLuint vertices) {
  const std::uint32_t zero = 0;
  glNamedBufferSubData(counter, 0, sizeof(zero), &zero);
  march_.use();
  const ParamsBinding bound(params_.id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, gpu::kDensityBinding, density_.id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, gpu::kEdgeTableBinding, edgeTable_.id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, gpu::kTriTableBinding, triTable_.id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, gpu::kVertexBinding, vertices);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, gpu::kCounterBinding, counter);
  const GLuint groups = gpu::marchGroups(n_);
  glDispatchCompute(groups, groups, groups);
}

void PlanetGpu::pollReadback() const {
  if (!readbackPending_ || !readbackFence_.wait(0)) return;
  gpu::DrawArraysIndirectCommand cmd{};
  glGetNamedBufferSubData(readback_.id(), 0, sizeof(cmd), &cmd);
  triangles_ = cmd.count / 3u;
  readbackPending_ = false;
  readbackFence_.reset();
}

std::uint64_t PlanetGpu::triangleCount() const {
  pollReadback();
  return triangles_;
}

passes::GeometryBuffers PlanetGpu::buffers() const {
  return {vertices_.id(), vertices_.size(), indirect_.id(), indirect_.size()};
}

void PlanetGpu::drawIndirect() const {
  GLint vao = 0;
  glGetIntegerv(GL_VERTEX_ARRAY_BINDING, &vao);
  if (vao == 0) glBindVertexArray(emptyVao_.id()); // core profile draws need some VAO; no attributes
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kVertexPullBinding, vertices_.id());
  glBindBuffer(GL_DRAW_INDIRECT_BUFFER, indirect_.id());
  glDrawArraysIndirect(GL_TRIANGLES, nullptr);
  glBindBuffer(GL_DRAW_INDIRECT_BUFFER, 0);
  if (vao == 0) glBindVertexArray(0);
}

void PlanetGpu::drawGBuffer(GLuint viewUbo) {
  gbuffer_.use();
  glBindBufferBase(GL_UNIFORM_BUFFER, 0, viewUbo);
  drawIndirect();
}

void PlanetGpu::drawShadow(const glm::mat4& lightViewProj, int /*cascade: the pass binds the layer*/) {
  shadow_.use();
  glUniformMatrix4fv(shadow_.uniform("uLightViewProj"), 1, GL_FALSE, glm::value_ptr(lightViewProj));
  drawIndirect();
}

gpu::DrawArraysIndirectCommand PlanetGpu::readIndirect() const {
  gl::hostAccessBarrier();
  gpu::DrawArraysIndirectCommand cmd{};
  indirect_.read(&cmd, sizeof(cmd));
  return cmd;
}

std::vector<MeshVertex> PlanetGpu::readMesh() const {
  const gpu::DrawArraysIndirectCommand cmd = readIndirect();
  std::vector<MeshVertex> out(cmd.count);
  if (!out.empty()) vertices_.read(out.data(), out.size() * sizeof(MeshVertex));
  return out;
}

std::vector<MeshVertex> PlanetGpu::readVertexBuffer() const {
  gl::hostAccessBarrier();
  return vertices_.readAll<MeshVertex>();
}

std::vector<float> PlanetGpu::readDensityMirror() const {
  gl::hostAccessBarrier();
  return density_.readAll<float>();
}

void PlanetGpu::dispatchMarchNow() {
  gl::ScopedDebugGroup group("PlanetMC.dispatchNow");
  immediate_.run([this](render_graph::RenderGraph& g) {
    render_graph::BufferHandle vertices =
        g.importBuffer("Planet.vertices", {vertices_.size()}, vertices_.id());
    render_graph::BufferHandle indirect =
        g.importBuffer("Planet.indirect", {indirect_.size()}, indirect_.id());
    addMarchPasses(g, vertices, indirect);
  });
  marchScheduled_ = false;
  ++marchCount_;
}

double measureMarchMs(PlanetGpu& gpu, int iterations, bool finishCpu) {
  if (iterations < 1) iterations = 1;
  gpu.dispatchMarchNow(); // warm-up: first-use shader compiles and allocations
  glFinish();
  double totalMs = 0.0;
  if (finishCpu) {
    for (int i = 0; i < iterations; ++i) {
      const auto t0 = std::chrono::steady_clock::now();
      gpu.dispatchMarchNow();
      glFinish();
      totalMs += std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    }
  } else {
    gl::Query query(GL_TIME_ELAPSED, "planet.marchTimer");
    for (int i = 0; i < iterations; ++i) {
      glBeginQuery(GL_TIME_ELAPSED, query.id());
      gpu.dispatchMarchNow();
      glEndQuery(GL_TIME_ELAPSED);
      totalMs += static_cast<double>(query.result()) * 1e-6; // blocks: a benchmark, not a frame
    }
  }
  return totalMs / iterations;
}

} // namespace terranaut::planet
