// PlanetGpu: dirty-row density upload, per-chunk recount and range placement, the march/write-commands
// graph passes, the per-view cull pass and the multi-draw-indirect terrain draws.
#include "planet/planet_gpu.h"

#include "gl/debug_output.h"
#include "gl/readback.h"
#include "passes/render_data.h"
#include "passes/slots.h"
#include "planet/chunk_cull.h"
#include "planet/mc_tables.h"
#include "planet/planet_density.h"

#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>

namespace terranaut::planet {

namespace {

constexpr std::uint64_t kMaxPoolVertices = 0xFFFFFF00u; // commands address vertices with 32 bits

gl::Buffer makeBuffer(std::size_t bytes, const void* data, const char* label,
                      GLbitfield flags = GL_DYNAMIC_STORAGE_BIT) {
  return gl::Buffer(gl::BufferDesc{bytes, flags, data, label});
}

int checkedGrid(int n) {
  if (n < PlanetDensity::kMinGrid || n > PlanetDensity::kMaxGrid)
    throw std::invalid_argument("PlanetGpu: grid " + std::to_string(n) + " outside [" +
                                std::to_string(PlanetDensity::kMinGrid) + ", " +
                                std::to_string(PlanetDensity::kMaxGrid) + "]");
  return n;
}

unsigned bricksPerChunk(const ChunkGrid& g) {
  const unsigned b = static_cast<unsigned>(g.chunkCells()) / gpu::kLocalSize;
  return b * b * b;
}

// The renderer's view block owns uniform binding 0 for the whole frame; the march params borrow it
// for one dispatch and hand it back.
class ParamsBinding {
public:
  explicit ParamsBinding(GLuint params) {
    glGetIntegeri_v(GL_UNIFORM_BUFFER_BINDING, gpu::kParamsBinding, &previous_);
    glBindBufferBase(GL_UNIFORM_BUFFER, gpu::kParamsBinding, params);
  }
  ~ParamsBinding() {
    glBindBufferBase(GL_UNIFORM_BUFFER, gpu::kParamsBinding, static_cast<GLuint>(previous_));
  }
  ParamsBinding(const ParamsBinding&) = delete;
  ParamsBinding& operator=(const ParamsBinding&) = delete;

private:
  GLint previous_ = 0;
};

} // namespace

PlanetGpu::PlanetGpu(const gl::ShaderLoader& loader, int n, PlanetGpuOptions options)
    : n_(checkedGrid(n)), options_(options), grid_(n, options.chunkCells), pool_(grid_.count()),
      march_(gl::Program::compute(loader, "planet/march.comp.glsl")),
      writeCommands_(gl::Program::compute(loader, "planet/write_commands.comp.glsl")),
      cull_(gl::Program::compute(loader, "planet/cull.comp.glsl")),
      gbuffer_(gl::Program::graphics(loader, "planet/terrain_gbuffer.vert.glsl",
                                     "planet/terrain_gbuffer.frag.glsl")),
      shadow_(
          gl::Program::graphics(loader, "planet/terrain_shadow.vert.glsl", "gbuffer/depth_only.frag.glsl")),
      occupied_(static_cast<std::size_t>(grid_.count())), nearestAir_(std::numeric_limits<float>::infinity()),
      emptyVao_("planet.emptyVao") {
  static_assert(gpu::kCullViews == 1 + passes::kCascadeCount, "the G-buffer view and every cascade");
  // Job indices ride in gl_WorkGroupID.y, whose guaranteed range is 65535.
  if (grid_.count() > 65535)
    throw std::invalid_argument("PlanetGpu: more than 65535 chunks; use bigger chunks");
  const std::size_t side = static_cast<std::size_t>(n);
  const std::size_t chunks = static_cast<std::size_t>(grid_.count());
  const std::vector<gpu::ChunkDraw> empty(chunks, {{0, 1, 0, 0}, {}, {}}); // draw nothing until marched
  density_ = makeBuffer(side * side * side * sizeof(float), nullptr, "planet.density");
  edgeTable_ = makeBuffer(sizeof(kEdgeTable), kEdgeTable.data(), "planet.edgeTable", 0);
  triTable_ = makeBuffer(sizeof(kTriangleTable), kTriangleTable.data(), "planet.triTable", 0);
  params_ = makeBuffer(sizeof(gpu::MarchParams), nullptr, "planet.marchParams");
  const std::vector<std::uint32_t> zeros(chunks, 0u);
  counters_ = makeBuffer(chunks * sizeof(std::uint32_t), zeros.data(), "planet.jobCounters");
  commands_ = makeBuffer(chunks * sizeof(gpu::ChunkDraw), empty.data(), "planet.commands");
  jobBuffer_ = makeBuffer(chunks * sizeof(gpu::ChunkJob), nullptr, "planet.jobs");
  cullParamsBuffer_ = makeBuffer(sizeof(gpu::CullParams), nullptr, "planet.cullParams");
  culled_ = makeBuffer(gpu::kCullViews * chunks * sizeof(gpu::DrawArraysIndirectCommand), nullptr,
                       "planet.culledCommands");
}

void PlanetGpu::sync(PlanetDensity& density) {
  if (density.size() != n_)
    throw std::invalid_argument("PlanetGpu::sync: density grid " + std::to_string(density.size()) +
                                " != mirror grid " + std::to_string(n_));
  lastUpload_ = {};
  if (!uploadedOnce_ || density.isDirty()) {
    const bool everything = !uploadedOnce_;
    uploadDirty(density, everything);
    uploadedOnce_ = true;
    // Only ever shrinks: samples outside the box did not change, so the minimum stays a lower bound.
    nearestAir_ =
        std::min(nearestAir_, nearestAirSample(density, everything ? DirtyBox{glm::ivec3(0), glm::ivec3(n_)}
                                                                   : density.dirty()));
    schedule(density, everything);
    density.clearDirty();
  }
}

void PlanetGpu::uploadDirty(const PlanetDensity& density, bool everything) {
  const std::size_t n = static_cast<std::size_t>(n_);
  const DirtyBox box = everything ? DirtyBox{glm::ivec3(0), glm::ivec3(n_)} : density.dirty();
  const glm::ivec3 lo = glm::clamp(box.min, glm::ivec3(0), glm::ivec3(n_));
  const glm::ivec3 hi = glm::clamp(box.max, glm::ivec3(0), glm::ivec3(n_));
  if (glm::any(glm::lessThanEqual(hi, lo)))
    return;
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
  for (std::size_t z = z0; z < z1; ++z)
    upload(n * (y0 + n * z), n * (y1 - y0));
}

void PlanetGpu::schedule(const PlanetDensity& density, bool everything) {
  lastRemesh_ = {};
  const DirtyBox box = everything ? DirtyBox{glm::ivec3(0), glm::ivec3(n_)} : density.dirty();
  const std::vector<int> touched = grid_.touched(box);
  std::vector<std::uint32_t> counts;
  std::vector<CellBox> occupied;
  // Threads only pay for themselves on big recounts (the first sync, a huge brush); an edit is a few chunks.
  countChunkTriangles(gridOf(density), grid_, touched, counts, touched.size() > 64 ? 0 : 1, &occupied);
  for (std::size_t i = 0; i < touched.size(); ++i)
    occupied_[static_cast<std::size_t>(touched[i])] = occupied[i];
  for (const ChunkPool::Job& j : jobs_)
    pool_.markPending(j.chunk); // scheduled but not marched yet
  pool_.setCounts(touched, counts);
  lastRemesh_.chunksTouched = touched.size();

  if (const std::uint64_t need = pool_.place()) {
    // Room for the surface plus an eighth for sculpting, or half again the old pool, whichever is more.
    const std::uint64_t want = std::max(need + need / 8, pool_.capacity() + pool_.capacity() / 2);
    if (growPool(want) || growPool(need)) {
      pool_.relayout(vertices_.size() / sizeof(MeshVertex));
      lastRemesh_.relayout = true;
      poolError_.clear();
    } else {
      const std::string msg =
          "terrain mesh pool cannot grow to " + std::to_string(need * sizeof(MeshVertex) >> 20) +
          " MB: keeping the last good mesh of " + std::to_string(pool_.unplacedCount()) + " chunks";
      if (msg != poolError_)
        std::fprintf(stderr, "terranaut: %s\n", msg.c_str());
      poolError_ = msg;
    }
  } else if (pool_.unplacedCount() == 0) {
    poolError_.clear();
  }
  jobs_ = pool_.takeJobs(marchJobs_);
  lastRemesh_.jobs = jobs_.size();
  lastRemesh_.marchedJobs = marchJobs_;
}

bool PlanetGpu::growPool(std::uint64_t vertices) {
  vertices = std::min(vertices, kMaxPoolVertices);
  const std::size_t bytes = static_cast<std::size_t>(vertices) * sizeof(MeshVertex);
  if (options_.maxPoolBytes && bytes > options_.maxPoolBytes)
    return false;
  while (glGetError() != GL_NO_ERROR) {
  } // so the check below sees only this allocation's error
  gl::Buffer grown = makeBuffer(bytes, nullptr, "planet.vertexPool", 0);
  bool outOfMemory = false;
  for (GLenum e = glGetError(); e != GL_NO_ERROR; e = glGetError())
    outOfMemory |= e == GL_OUT_OF_MEMORY;
  if (outOfMemory)
    return false;
  vertices_ = std::move(grown); // GL keeps the old storage alive until the draws that read it are done
  return true;
}

void PlanetGpu::addGpuUpdate(render_graph::RenderGraph& graph, passes::DrawerBufferHandles& handles) {
  culledThisFrame_ = false; // a new frame: draw the full list unless this frame culls
  addMarchPass(graph, &handles);
}

float PlanetGpu::occluderRadius() const {
  // A chunk that did not fit keeps an older mesh, which the field's core ball says nothing about.
  return poolError_.empty()
             ? planet::occluderRadius(nearestAir_, 2.0f * kVolumeHalfExtent / static_cast<float>(n_ - 1))
             : 0.0f;
}

void PlanetGpu::addCullPass(render_graph::RenderGraph& graph, passes::DrawerBufferHandles& handles,
                            const passes::DrawViews& views) {
  namespace rg = render_graph;
  const float cell = 2.0f * kVolumeHalfExtent / static_cast<float>(n_ - 1);
  gpu::CullParams& p = cullParams_;
  const int shadows = std::clamp(views.shadowCascades, 0, passes::kCascadeCount);
  p.counts = glm::uvec4(static_cast<unsigned>(grid_.count()), static_cast<unsigned>(1 + shadows),
                        static_cast<unsigned>(n_), 0u);
  p.originCell = glm::vec4(glm::vec3(-kVolumeHalfExtent), cell);
  p.occluder = glm::vec4(occluderRadius(), 0.0f, 0.0f, 0.0f);
  // The G-buffer: the whole clip volume of the matrix it draws with, near plane included (no depth clamp).
  p.views[0] = clipRectView(views.cameraViewProj, glm::vec4(-1.0f, -1.0f, 1.0f, 1.0f), true,
                            views.cameraPosition, gpu::kCullEyePoint);
  // A cascade: its map's side planes only (casters before or past its depth range are clamped, not
  // clipped), and the core ball's shadow toward the sun.
  for (int c = 0; c < passes::kCascadeCount; ++c)
    p.views[1 + c] =
        clipRectView(views.shadowViewProj[static_cast<std::size_t>(c)], glm::vec4(-1.0f, -1.0f, 1.0f, 1.0f),
                     false, views.towardSun, gpu::kCullEyeDirection);

  const rg::BufferHandle commands =
      handles.indirect.valid() ? handles.indirect
                               : graph.importBuffer("Planet.indirect", {commands_.size()}, commands_.id());
  const rg::BufferHandle culled = graph.importBuffer("Planet.culled", {culled_.size()}, culled_.id());
  struct CullData {
    rg::BufferHandle commands, culled;
  };
  const CullData& d = graph.addPass<CullData>(
      "PlanetCull",
      [&](rg::PassBuilder& b, CullData& data) {
        data.commands = b.read(commands, rg::Usage::SsboRead);
        data.culled = b.write(culled, rg::Usage::SsboWrite);
      },
      [this, params = p](const CullData&, rg::PassResources&) { recordCull(params); });
  handles.indirect = d.commands;
  handles.culled = d.culled;
  culledThisFrame_ = true;
}

void PlanetGpu::recordCull(const gpu::CullParams& params) {
  glNamedBufferSubData(cullParamsBuffer_.id(), 0, sizeof(params), &params);
  cull_.use();
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, gpu::kDensityBinding, density_.id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, gpu::kCommandBinding, commands_.id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, gpu::kCullParamsBinding, cullParamsBuffer_.id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, gpu::kCulledBinding, culled_.id());
  glDispatchCompute((params.counts.x + gpu::kCullGroupSize - 1) / gpu::kCullGroupSize, params.counts.y, 1);
}

void PlanetGpu::addMarchPass(render_graph::RenderGraph& graph, passes::DrawerBufferHandles* entry) {
  namespace rg = render_graph;
  if (jobs_.empty())
    return;
  ++marchCount_;

  rg::BufferHandle vertices = entry && entry->vertices.valid()
                                  ? entry->vertices
                                  : graph.importBuffer("Planet.vertices", {vertices_.size()}, vertices_.id());
  rg::BufferHandle commands = entry && entry->indirect.valid()
                                  ? entry->indirect
                                  : graph.importBuffer("Planet.indirect", {commands_.size()}, commands_.id());
  rg::BufferHandle counters = graph.importBuffer("Planet.counters", {counters_.size()}, counters_.id());

  struct MarchData {
    rg::BufferHandle counters, vertices;
  };
  const MarchData& m = graph.addPass<MarchData>(
      "PlanetMC.march",
      [&](rg::PassBuilder& b, MarchData& d) {
        d.counters = b.write(counters, rg::Usage::SsboWrite);
        d.vertices = b.write(vertices, rg::Usage::SsboWrite);
        b.sideEffect();
      },
      [this](const MarchData&, rg::PassResources&) { recordMarch(); });

  struct CommandData {
    rg::BufferHandle counters, commands;
  };
  const CommandData& w = graph.addPass<CommandData>(
      "PlanetMC.writeCommands",
      [&](rg::PassBuilder& b, CommandData& d) {
        d.counters = b.write(m.counters, rg::Usage::SsboWrite); // reads the counts, then zeroes them
        d.commands = b.write(commands, rg::Usage::SsboWrite);
        b.sideEffect();
      },
      [this](const CommandData&, rg::PassResources&) { recordWriteCommands(); });

  if (entry) {
    entry->vertices = m.vertices;
    entry->indirect = w.commands;
  }
}

void PlanetGpu::recordMarch() {
  std::vector<gpu::ChunkJob> gpuJobs;
  gpuJobs.reserve(jobs_.size());
  for (const ChunkPool::Job& j : jobs_) {
    const CellBox c = grid_.cells(j.chunk);
    const CellBox& o = occupied_[static_cast<std::size_t>(j.chunk)];
    gpuJobs.push_back({glm::ivec4(c.min, j.chunk), glm::ivec4(c.max, 0),
                       glm::uvec4(static_cast<unsigned>(j.first), static_cast<unsigned>(j.capacity), 0u, 0u),
                       glm::ivec4(o.min, 0), glm::ivec4(o.max, 0)});
  }
  glNamedBufferSubData(jobBuffer_.id(), 0, static_cast<GLsizeiptr>(gpuJobs.size() * sizeof(gpu::ChunkJob)),
                       gpuJobs.data());
  // Origin and cell size depend on n alone: PlanetDensity's own expression, without building a 64 MB
  // probe volume per march at 256^3.
  const float cell = 2.0f * kVolumeHalfExtent / static_cast<float>(n_ - 1);
  const gpu::MarchParams params = gpu::makeMarchParams(
      n_, glm::vec3(-kVolumeHalfExtent), cell, static_cast<unsigned>(jobs_.size()), bricksPerChunk(grid_));
  glNamedBufferSubData(params_.id(), 0, sizeof(params), &params);
  recordedJobs_ = jobs_.size();
  const std::size_t marched = marchJobs_;
  jobs_.clear();
  marchJobs_ = 0;
  if (marched == 0)
    return;
  march_.use();
  const ParamsBinding bound(params_.id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, gpu::kDensityBinding, density_.id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, gpu::kEdgeTableBinding, edgeTable_.id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, gpu::kTriTableBinding, triTable_.id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, gpu::kVertexBinding, vertices_.id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, gpu::kCounterBinding, counters_.id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, gpu::kJobBinding, jobBuffer_.id());
  glDispatchCompute(bricksPerChunk(grid_), static_cast<GLuint>(marched), 1);
}

void PlanetGpu::recordWriteCommands() {
  if (recordedJobs_ == 0)
    return;
  writeCommands_.use();
  const ParamsBinding bound(params_.id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, gpu::kCounterBinding, counters_.id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, gpu::kCommandBinding, commands_.id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, gpu::kJobBinding, jobBuffer_.id());
  glDispatchCompute(
      static_cast<GLuint>((recordedJobs_ + gpu::kCommandGroupSize - 1) / gpu::kCommandGroupSize), 1, 1);
  recordedJobs_ = 0;
}

passes::GeometryBuffers PlanetGpu::buffers() const {
  return {vertices_.id(), vertices_.size(), commands_.id(), commands_.size()};
}

std::size_t PlanetGpu::meshBytes() const {
  return vertices_.size() + commands_.size() + counters_.size() + jobBuffer_.size() + culled_.size();
}

void PlanetGpu::drawIndirect(GLuint commands, std::size_t offset, GLsizei stride) const {
  if (!vertices_)
    return; // nothing marched yet
  GLint vao = 0;
  glGetIntegerv(GL_VERTEX_ARRAY_BINDING, &vao);
  if (vao == 0)
    glBindVertexArray(emptyVao_.id()); // core profile draws need some VAO; no attributes
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, kVertexPullBinding, vertices_.id());
  glBindBuffer(GL_DRAW_INDIRECT_BUFFER, commands);
  // One command per chunk; gl_VertexID starts at the command's first, so vertex pulling needs no offset.
  glMultiDrawArraysIndirect(GL_TRIANGLES, reinterpret_cast<const void*>(offset), grid_.count(), stride);
  glBindBuffer(GL_DRAW_INDIRECT_BUFFER, 0);
  if (vao == 0)
    glBindVertexArray(0);
}

void PlanetGpu::drawGBuffer(GLuint viewUbo) {
  gbuffer_.use();
  glBindBufferBase(GL_UNIFORM_BUFFER, passes::slots::kViewBlock, viewUbo);
  if (culledThisFrame_)
    drawIndirect(culled_.id(), 0, sizeof(gpu::DrawArraysIndirectCommand));
  else
    drawIndirect(commands_.id(), 0, sizeof(gpu::ChunkDraw));
}

void PlanetGpu::drawShadow(const glm::mat4& lightViewProj, int cascade) {
  shadow_.use();
  glUniformMatrix4fv(shadow_.uniform("uLightViewProj"), 1, GL_FALSE, glm::value_ptr(lightViewProj));
  const std::size_t view = 1 + static_cast<std::size_t>(std::clamp(cascade, 0, passes::kCascadeCount - 1));
  if (culledThisFrame_ && view < cullParams_.counts.y)
    drawIndirect(culled_.id(),
                 view * static_cast<std::size_t>(grid_.count()) * sizeof(gpu::DrawArraysIndirectCommand),
                 sizeof(gpu::DrawArraysIndirectCommand));
  else
    drawIndirect(commands_.id(), 0, sizeof(gpu::ChunkDraw));
}

std::vector<gpu::ChunkDraw> PlanetGpu::readDraws() const {
  gl::hostAccessBarrier(); // synchronous read-back outside any frame (src/gl/readback.h)
  return commands_.readAll<gpu::ChunkDraw>();
}

std::vector<gpu::DrawArraysIndirectCommand> PlanetGpu::readCommands() const {
  std::vector<gpu::DrawArraysIndirectCommand> out;
  for (const gpu::ChunkDraw& d : readDraws())
    out.push_back(d.command);
  return out;
}

std::vector<int> PlanetGpu::chunksDrawnPerView() const {
  const std::vector<gpu::DrawArraysIndirectCommand> all = readCulled();
  const std::size_t chunks = static_cast<std::size_t>(grid_.count());
  std::vector<int> drawn;
  for (std::size_t v = 0; v < cullParams_.counts.y; ++v)
    drawn.push_back(static_cast<int>(std::count_if(
        all.begin() + static_cast<std::ptrdiff_t>(v * chunks),
        all.begin() + static_cast<std::ptrdiff_t>((v + 1) * chunks),
        [](const gpu::DrawArraysIndirectCommand& c) { return c.count > 0 && c.instanceCount > 0; })));
  return drawn;
}

int PlanetGpu::nonEmptyChunks() const {
  const std::vector<gpu::DrawArraysIndirectCommand> cmds = readCommands();
  return static_cast<int>(std::count_if(cmds.begin(), cmds.end(),
                                        [](const gpu::DrawArraysIndirectCommand& c) { return c.count > 0; }));
}

std::vector<gpu::DrawArraysIndirectCommand> PlanetGpu::readCulled() const {
  gl::hostAccessBarrier(); // synchronous read-back outside any frame (src/gl/readback.h)
  return culled_.readAll<gpu::DrawArraysIndirectCommand>();
}

std::vector<MeshVertex> PlanetGpu::readMesh() const {
  const std::vector<gpu::DrawArraysIndirectCommand> cmds = readCommands();
  const std::vector<MeshVertex> pool = readPool();
  std::vector<MeshVertex> out;
  for (const gpu::DrawArraysIndirectCommand& c : cmds)
    if (c.count && c.first + static_cast<std::size_t>(c.count) <= pool.size())
      out.insert(out.end(), pool.begin() + c.first, pool.begin() + c.first + c.count);
  return out;
}

std::vector<MeshVertex> PlanetGpu::readPool() const {
  gl::hostAccessBarrier(); // synchronous read-back outside any frame (src/gl/readback.h)
  return vertices_ ? vertices_.readAll<MeshVertex>() : std::vector<MeshVertex>{};
}

std::vector<float> PlanetGpu::readDensityMirror() const {
  gl::hostAccessBarrier(); // synchronous read-back outside any frame (src/gl/readback.h)
  return density_.readAll<float>();
}

void PlanetGpu::dispatchMarchNow(bool everything) {
  gl::ScopedDebugGroup group("PlanetMC.dispatchNow");
  if (everything) { // every non-empty chunk, plus the zero commands of chunks scheduled empty
    std::vector<ChunkPool::Job> all = pool_.allJobs();
    all.insert(all.end(), jobs_.begin() + static_cast<std::ptrdiff_t>(marchJobs_), jobs_.end());
    marchJobs_ = all.size() - (jobs_.size() - marchJobs_);
    jobs_ = std::move(all);
  }
  if (jobs_.empty())
    return;
  // The frame's two passes through a graph of their own: it derives the barrier between them, and
  // its closing barrier makes the mesh visible to draws and read-backs.
  if (!immediate_)
    immediate_ = std::make_unique<render_graph::ImmediateGraph>();
  immediate_->run([this](render_graph::RenderGraph& g) { addMarchPass(g); });
}

double measureMarchMs(PlanetGpu& gpu, int iterations, bool finishCpu) {
  if (iterations < 1)
    iterations = 1;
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
