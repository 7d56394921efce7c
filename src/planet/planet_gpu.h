// PlanetGpu: the GPU mirror of PlanetDensity, the marching-cubes compute passes and the vertex-pulled
// terrain drawer (G-buffer + shadow cascades, glDrawArraysIndirect). The CPU field stays the truth.
#pragma once

#include "gl/buffer.h"
#include "gl/objects.h"
#include "gl/program.h"
#include "passes/frame_inputs.h"
#include "passes/renderer.h"
#include "planet/cpu_marcher.h"
#include "planet/mc_gpu_layout.h"
#include "render_graph/gl_backend.h"
#include "render_graph/render_graph.h"

#include <cstddef>
#include <cstdint>
#include <vector>

namespace terranaut::planet {

class PlanetDensity;

// Bytes uploaded by the last sync(), for tests and the HUD.
struct UploadStats {
  std::size_t bytes = 0;
  std::size_t ranges = 0; // glNamedBufferSubData calls
};

class PlanetGpu final : public passes::GeometryDrawer {
public:
  static constexpr unsigned kVertexPullBinding = 3; // glsl/planet/terrain_layout.glsl

  // Capacity for a heavily sculpted planet: 4x the triangles of a surface hugging all six volume faces.
  static std::size_t autoMaxVertices(int n);

  // maxVertices = 0 picks autoMaxVertices(n). guardVertices extra records sit past the capacity,
  // never written by the march (tests fill them with a sentinel to prove it).
  PlanetGpu(const gl::ShaderLoader& loader, int n, std::size_t maxVertices = 0, std::size_t guardVertices = 0);

  // Uploads what changed since the last sync (the whole field the first time), clears the density's
  // dirty box and schedules a march. Upload granularity: for every z-slab the dirty box touches, the
  // contiguous run of full rows y0..y1-1 (one glNamedBufferSubData per slab, or one for the whole
  // z-range when the box spans every row). Throws std::invalid_argument when density.size() != n.
  void sync(PlanetDensity& density);
  // Adds "PlanetMC.march", "PlanetMC.writeIndirect" and "PlanetMC.countCopy" when a march is
  // scheduled; nothing otherwise.
  // Uses this drawer's entry in the blackboard's GeometryBufferHandles when the renderer imported the
  // buffers (and stores the written versions back so the draws order after the march); imports them
  // itself otherwise. Both passes are side effects so a graph without draws still marches.
  void addMarchPass(render_graph::RenderGraph& graph);
  bool marchScheduled() const { return marchScheduled_; }
  std::uint64_t marchCount() const { return marchCount_; }
  const UploadStats& lastUpload() const { return lastUpload_; }

  passes::GeometryBuffers buffers() const override;
  // The march passes as the drawer's GPU update (the renderer imported the buffers).
  void addGpuUpdate(render_graph::RenderGraph& graph, passes::DrawerBufferHandles& handles) override;

  // passes::GeometryDrawer
  const char* name() const override { return "Planet"; }
  void drawGBuffer(GLuint viewUbo) override;
  void drawShadow(const glm::mat4& lightViewProj, int cascade) override;
  // Triangles of the latest march whose readback has landed (a fence, polled here and in sync(), never
  // waited on): lags the march by a frame or two, 0 before the first one lands.
  std::uint64_t triangleCount() const override;

  // Synchronous read-backs (stall the pipeline): --export-mesh, tests, benchmarks.
  std::vector<MeshVertex> readMesh() const;                // the drawn vertices (clamped count)
  gpu::DrawArraysIndirectCommand readIndirect() const;
  std::vector<MeshVertex> readVertexBuffer() const;        // capacity + guard records, raw
  std::vector<float> readDensityMirror() const;

  int size() const { return n_; }
  std::size_t maxVertices() const { return maxVertices_; }
  std::size_t guardVertices() const { return guardVertices_; }
  GLuint vertexBuffer() const { return vertices_.id(); }

  // Runs the two march kernels right now, outside any graph (benchmarks; the caller times them).
  void dispatchMarchNow();

private:
  void uploadDirty(const PlanetDensity& density, bool everything);
  // The three graph passes; vertices/indirect come in as handles and leave as their written versions.
  void addMarchPasses(render_graph::RenderGraph& graph, render_graph::BufferHandle& vertices,
                      render_graph::BufferHandle& indirect);
  void recordMarch(GLuint counter, GLuint vertices); // counter reset + cs_march
  void pollReadback() const;
  void drawIndirect() const;

  int n_;
  std::size_t maxVertices_;
  std::size_t guardVertices_;
  gl::Program march_, writeIndirect_, gbuffer_, shadow_;
  gl::Buffer density_, edgeTable_, triTable_, params_, vertices_, counter_, indirect_, readback_;
  gl::VertexArray emptyVao_;
  bool uploadedOnce_ = false;
  bool marchScheduled_ = false;
  std::uint64_t marchCount_ = 0;
  UploadStats lastUpload_;
  mutable gl::Fence readbackFence_;
  mutable bool readbackPending_ = false;
  mutable std::uint64_t triangles_ = 0;
  render_graph::ImmediateGraph immediate_; // dispatchMarchNow
};

// GPU time of one march (cs_march + cs_write_indirect) in milliseconds, averaged over `iterations`
// after one warm-up. finishCpu = true brackets each march with glFinish and a steady clock (llvmpipe,
// whose timer queries are not meaningful); false uses a GL_TIME_ELAPSED query per march.
double measureMarchMs(PlanetGpu& gpu, int iterations, bool finishCpu);

} // namespace terranaut::planet
