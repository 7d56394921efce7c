// PlanetGpu: the GPU mirror of PlanetDensity and the chunked marching-cubes remesh. The volume's cells are
// split into chunks (chunk_grid.h); an edit re-marches only the chunks its dirty box touches, each into its
// own range of one pooled vertex buffer (chunk_pool.h), and the terrain is drawn with one
// glMultiDrawArraysIndirect whose per-chunk commands the GPU writes. The CPU field stays the truth: the host
// sizes each range from its own exact table count, so nothing is ever read back to draw. Each frame a
// cull pass copies the commands into one list per view (the G-buffer camera, each shadow cascade) with
// the chunks that cannot reach that view switched off (planet/chunk_cull.h says why that is safe).
#pragma once

#include "gl/buffer.h"
#include "gl/objects.h"
#include "gl/program.h"
#include "passes/draw_views.h"
#include "passes/frame_inputs.h"
#include "passes/renderer.h"
#include "planet/chunk_grid.h"
#include "planet/chunk_pool.h"
#include "planet/cpu_marcher.h"
#include "planet/mc_gpu_layout.h"
#include "render_graph/gl_backend.h"
#include "render_graph/render_graph.h"

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace terranaut::planet {

class PlanetDensity;

// Bytes uploaded by the last sync(), for tests and the HUD.
struct UploadStats {
  std::size_t bytes = 0;
  std::size_t ranges = 0; // glNamedBufferSubData calls
};

// What the last sync() scheduled.
struct RemeshStats {
  std::size_t chunksTouched = 0; // chunks the dirty box reached (recounted)
  std::size_t jobs = 0;          // chunks scheduled (touched, plus every chunk after a pool re-layout)
  std::size_t marchedJobs = 0;   // of those, non-empty (the rest only get a zero command)
  bool relayout = false;         // the pool grew (or was first sized) and every chunk re-marches
};

struct PlanetGpuOptions {
  int chunkCells = ChunkGrid::kDefaultChunkCells;
  // Pool size the GPU may not exceed, in bytes; 0 = whatever GL grants. Tests use it to stand in for
  // GL_OUT_OF_MEMORY.
  std::size_t maxPoolBytes = 0;
};

class PlanetGpu final : public passes::GeometryDrawer {
public:
  static constexpr unsigned kVertexPullBinding = 3; // glsl/planet/terrain_layout.glsl

  // Throws std::invalid_argument for a grid outside PlanetDensity's range or a bad chunk size.
  PlanetGpu(const gl::ShaderLoader& loader, int n, PlanetGpuOptions options = {});

  // Uploads what changed since the last sync (the whole field the first time), recounts the chunks the
  // dirty box touches, places their ranges (growing the pool when needed), clears the density's dirty box
  // and schedules a march. Throws std::invalid_argument when density.size() != n.
  void sync(PlanetDensity& density);
  // Adds "PlanetMC.march" + "PlanetMC.writeCommands" when a march is scheduled; nothing otherwise.
  // Uses `entry` (this drawer's handles, passed in by the frame) when the renderer imported the
  // buffers, and stores the written versions back so the draws order after the march; imports them
  // itself when null. Both passes are side effects so a graph without draws still marches.
  void addMarchPass(render_graph::RenderGraph& graph, passes::DrawerBufferHandles* entry = nullptr);
  bool marchScheduled() const { return !jobs_.empty(); }
  std::uint64_t marchCount() const { return marchCount_; }
  const UploadStats& lastUpload() const { return lastUpload_; }
  const RemeshStats& lastRemesh() const { return lastRemesh_; }

  passes::GeometryBuffers buffers() const override;
  // The march passes as the drawer's GPU update in the renderer's frame (addMarchPass on `handles`).
  void addGpuUpdate(render_graph::RenderGraph& graph, passes::DrawerBufferHandles& handles) override;
  // "PlanetCull": reads the commands (handles.indirect, or its own import), writes one command list per
  // view into handles.culled; this frame's drawGBuffer/drawShadow then draw from those lists.
  void addCullPass(render_graph::RenderGraph& graph, passes::DrawerBufferHandles& handles,
                   const passes::DrawViews& views) override;
  // The cull set-up addCullPass built last (tests hand it to cullReference).
  const gpu::CullParams& lastCullParams() const { return cullParams_; }
  // Radius of the ball the cull treats as solid (0 = none): planet/chunk_cull.h occluderRadius.
  float occluderRadius() const;

  // passes::GeometryDrawer
  const char* name() const override { return "Planet"; }
  void drawGBuffer(GLuint viewUbo) override;
  void drawShadow(const glm::mat4& lightViewProj, int cascade) override;
  // The host's exact count for the current field (what the GPU draws once the scheduled march ran).
  std::uint64_t triangleCount() const override { return pool_.triangles(); }

  // Non-empty after the pool failed to grow (GL_OUT_OF_MEMORY or maxPoolBytes): the chunks that did not
  // fit keep their last good mesh. Cleared when a later sync places everything.
  const std::string& poolError() const { return poolError_; }

  // Synchronous read-backs (stall the pipeline): --export-mesh, tests, benchmarks.
  std::vector<MeshVertex> readMesh() const; // every chunk's drawn vertices, in chunk order
  std::vector<gpu::DrawArraysIndirectCommand> readCommands() const;
  std::vector<gpu::ChunkDraw> readDraws() const; // commands with the cells the cull tests
  // The last cull's lists, view-major (gpu::kCullViews x chunks; views past the last cull's are stale).
  std::vector<gpu::DrawArraysIndirectCommand> readCulled() const;
  // Chunks each view of the last cull draws (G-buffer first, then the cascades), and the non-empty
  // chunks there are: --dump-state's terrain_chunks_drawn. Reads back (stalls).
  std::vector<int> chunksDrawnPerView() const;
  int nonEmptyChunks() const;
  std::vector<MeshVertex> readPool() const; // the whole pooled buffer, raw
  std::vector<float> readDensityMirror() const;

  int size() const { return n_; }
  const ChunkGrid& chunks() const { return grid_; }
  const ChunkPool& pool() const { return pool_; }
  GLuint poolBuffer() const { return vertices_.id(); }
  std::size_t poolBytes() const { return vertices_.size(); }
  std::size_t meshBytes() const; // pool + commands + counters + jobs

  // Runs the march kernels right now, outside the frame, through a graph of its own (benchmarks and
  // tests; the caller times them): the scheduled jobs, or with everything = true every non-empty chunk.
  void dispatchMarchNow(bool everything = true);

private:
  void uploadDirty(const PlanetDensity& density, bool everything);
  void schedule(const PlanetDensity& density, bool everything);
  bool growPool(std::uint64_t vertices);
  void recordMarch();         // jobs upload + cs_march
  void recordWriteCommands(); // cs_write_commands
  void drawIndirect(GLuint commands, std::size_t offset, GLsizei stride) const;
  void recordCull(const gpu::CullParams& params);
  std::unique_ptr<render_graph::ImmediateGraph> immediate_; // dispatchMarchNow's graph, made on first use

  int n_;
  PlanetGpuOptions options_;
  ChunkGrid grid_;
  ChunkPool pool_;
  gl::Program march_, writeCommands_, cull_, gbuffer_, shadow_;
  gl::Buffer density_, edgeTable_, triTable_, params_, vertices_, counters_, commands_, jobBuffer_;
  gl::Buffer cullParamsBuffer_, culled_;
  std::vector<CellBox> occupied_; // per chunk: the cells the host's last count found triangles in
  float nearestAir_;              // nearestAirSample over every uploaded box (only ever shrinks)
  gpu::CullParams cullParams_{};
  bool culledThisFrame_ = false; // addCullPass ran since the last addGpuUpdate
  gl::VertexArray emptyVao_;
  std::vector<ChunkPool::Job> jobs_; // scheduled, taken by recordMarch
  std::size_t marchJobs_ = 0;        // jobs_ [0, marchJobs_) are non-empty
  std::size_t recordedJobs_ = 0;     // jobs of the last recordMarch (for cs_write_commands)
  bool uploadedOnce_ = false;
  std::uint64_t marchCount_ = 0;
  UploadStats lastUpload_;
  RemeshStats lastRemesh_;
  std::string poolError_;
};

// GPU time of one full march (cs_march + cs_write_commands over every non-empty chunk) in milliseconds,
// averaged over `iterations` after one warm-up. finishCpu = true brackets each march with glFinish and a
// steady clock (llvmpipe, whose timer queries are not meaningful); false uses a GL_TIME_ELAPSED query.
double measureMarchMs(PlanetGpu& gpu, int iterations, bool finishCpu);

} // namespace terranaut::planet
