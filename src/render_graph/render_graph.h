// RenderGraph: one frame's passes and virtual resources. Passes declare accesses in setup; compile()
// orders, culls, assigns lifetimes and pooled textures and derives barriers; execute() runs them and
// hands each imported object's outstanding hazards to the GraphRuntime, which seeds them into the
// next graph that imports the same object, so barriers between frames are derived like any other.
//
// Capture rule (as in filament's FrameGraph): the setup lambda runs immediately inside addPass and may
// capture by reference; the execute lambda is stored until execute() and must capture by value.
#pragma once
#include "render_graph/backend.h"
#include "render_graph/blackboard.h"
#include "render_graph/pass_stats.h"
#include "render_graph/resource_pool.h"
#include "render_graph/types.h"

#include <iosfwd>
#include <memory>
#include <string>
#include <string_view>
#include <type_traits>
#include <unordered_map>
#include <utility>
#include <vector>

namespace terranaut::render_graph {

enum class TimingMode {
  Off,
  GpuQueries, // GL_TIMESTAMP pairs from a ring, read back only when available
  FinishCpu,  // glFinish around each pass and wall-clock it: for llvmpipe, whose timer queries lie
};

// $TERRANAUT_GRAPH_GUARD set and not "0": every pass runs under the bind check (bind_check.h).
bool bindGuardFromEnv();

struct RuntimeOptions {
  TimingMode timing = TimingMode::GpuQueries;
  int timerFrames = 4; // frames in flight in the timer ring
  // At most this many frames queued ahead of the GPU: execute() waits on the fence of the frame that
  // many frames back before recording. The frame's runtime uses timerFrames - 1, so a timer slot's
  // queries have landed when it comes round (a fast CPU on a GPU driver otherwise queues frames until
  // every timestamp is dropped). 0: unbounded (immediate graphs, tests of the ring alone).
  int framesInFlight = 0;
  int poolMaxIdleFrames = 3; // pooled objects unused this long are freed
  std::size_t statsHistory = 512;
  bool bindGuard = bindGuardFromEnv(); // fail a pass that binds a graph resource it did not declare
};

// What one mip level of an imported texture (or an imported buffer) still had outstanding when the
// last graph that touched it finished: a shader store and/or any access, and the barrier bits
// issued after each (glMemoryBarrier is global, so a later pass's barrier covers it too).
struct CarriedHazard {
  bool store = false;
  bool access = false;
  GLbitfield storeCovered = 0;
  GLbitfield accessCovered = 0;
  bool operator==(const CarriedHazard&) const = default;
};

// What survives from frame to frame: the backend, the transient pool, the timers and statistics, and
// the carried hazards of imported objects (keyed by kind and GL name).
class GraphRuntime {
public:
  static constexpr std::string_view kFrameStatsName = "<frame>";

  explicit GraphRuntime(Backend& backend, RuntimeOptions options = {});
  Backend& backend() { return backend_; }
  ResourcePool& pool() { return pool_; }
  const ResourcePool& pool() const { return pool_; }
  PassStatsTable& stats() { return stats_; }
  const PassStatsTable& stats() const { return stats_; }
  const GpuTimerRing& timers() const { return timers_; }
  GpuTimerRing& timers() { return timers_; }
  TimingMode timing() const { return timing_; }
  void setTimingMode(TimingMode mode) { timing_ = mode; }
  bool bindGuard() const { return bindGuard_; }
  void setBindGuard(bool on) { bindGuard_ = on; }
  std::uint64_t framesExecuted() const { return frames_; }
  void countFrame() { ++frames_; }
  // Frame pacing (RuntimeOptions::framesInFlight): paceFrame() before recording a frame waits for
  // the frame framesInFlight back; endFrame() fences the one just recorded.
  void paceFrame();
  void endFrame();
  ~GraphRuntime();
  GraphRuntime(const GraphRuntime&) = delete;
  GraphRuntime& operator=(const GraphRuntime&) = delete;

  // Per mip level (one entry for buffers); nullptr when no executed graph touched the object.
  const std::vector<CarriedHazard>* carried(ResourceKind kind, std::uint32_t id) const;
  void carry(ResourceKind kind, std::uint32_t id, std::vector<CarriedHazard> hazards);
  // For owners that delete an imported object: its name may come back for an unrelated one.
  void forget(ResourceKind kind, std::uint32_t id);
  // Someone issued glMemoryBarrier(bits) after the last graph (ImmediateGraph's closing barrier):
  // every carried hazard counts those bits as issued, so the next graph does not repeat them.
  void coverCarried(GLbitfield bits);

private:
  static std::uint64_t key(ResourceKind kind, std::uint32_t id) {
    return (static_cast<std::uint64_t>(kind) << 32) | id;
  }
  std::unordered_map<std::uint64_t, std::vector<CarriedHazard>> carried_;
  Backend& backend_;
  ResourcePool pool_;
  GpuTimerRing timers_;
  PassStatsTable stats_;
  TimingMode timing_;
  bool bindGuard_;
  std::uint64_t frames_ = 0;
  std::vector<std::uint32_t> frameFences_; // ring of framesInFlight fences, 0 = none yet
  std::size_t fenceHead_ = 0;
};

class RenderGraph;
class PassBindCheck;

// Handed to execute lambdas: resolves the pass's declared handles to GL names and descs.
class PassResources {
public:
  std::uint32_t texture(TextureHandle h) const;
  std::uint32_t buffer(BufferHandle h) const;
  const TextureDesc& desc(TextureHandle h) const;
  const BufferDesc& desc(BufferHandle h) const;
  std::string_view passName() const;

private:
  friend class RenderGraph;
  PassResources(const RenderGraph& graph, int pass) : graph_(graph), pass_(pass) {}
  const RenderGraph& graph_;
  int pass_;
};

// Handed to setup lambdas. Every access names its usage; write() returns the next version and the
// handle passed in is dead from then on (using it is reported by compile()).
class PassBuilder {
public:
  TextureHandle create(std::string_view name, const TextureDesc& desc);
  BufferHandle create(std::string_view name, const BufferDesc& desc);
  TextureHandle read(TextureHandle h, Usage usage, Subresource mips = {});
  BufferHandle read(BufferHandle h, Usage usage);
  // A write of some mips (Subresource::mip(n)) keeps the others' contents and their hazards.
  [[nodiscard]] TextureHandle write(TextureHandle h, Usage usage, Subresource mips = {});
  [[nodiscard]] BufferHandle write(BufferHandle h, Usage usage);
  const TextureDesc& desc(TextureHandle h) const;
  const BufferDesc& desc(BufferHandle h) const;
  void sideEffect(); // keep this pass even if nothing reads its outputs (readbacks, presents)

private:
  friend class RenderGraph;
  PassBuilder(RenderGraph& graph, int pass) : graph_(graph), pass_(pass) {}
  RenderGraph& graph_;
  int pass_;
};

class RenderGraph {
public:
  explicit RenderGraph(GraphRuntime& runtime);
  ~RenderGraph();
  RenderGraph(const RenderGraph&) = delete;
  RenderGraph& operator=(const RenderGraph&) = delete;

  template <class Data, class Setup, class Execute>
  const Data& addPass(std::string_view name, Setup&& setup, Execute&& execute) {
    static_assert(std::is_invocable_v<Setup&, PassBuilder&, Data&>, "setup(PassBuilder&, Data&)");
    static_assert(std::is_invocable_v<std::decay_t<Execute>&, const Data&, PassResources&>,
                  "execute(const Data&, PassResources&)");
    auto node = std::make_unique<TypedPass<Data, std::decay_t<Execute>>>(std::forward<Execute>(execute));
    Data& data = node->data;
    PassBuilder builder(*this, beginPass(name, std::move(node)));
    setup(builder, data);
    return data;
  }

  // An object owned outside the graph. Its hazards from earlier executed graphs are seeded from the
  // runtime; importing the same GL name twice in one graph tracks both handles as one object.
  TextureHandle importTexture(std::string_view name, const TextureDesc& desc, std::uint32_t glId);
  BufferHandle importBuffer(std::string_view name, const BufferDesc& desc, std::uint32_t glId);
  // A transient the first pass that writes it brings to life (no pass needed just to mint a handle).
  TextureHandle createTexture(std::string_view name, const TextureDesc& desc);
  BufferHandle createBuffer(std::string_view name, const BufferDesc& desc);
  // Descriptor lookups, valid for every live handle (setup code sizes its outputs from its inputs).
  const TextureDesc& desc(TextureHandle h) const;
  const BufferDesc& desc(BufferHandle h) const;
  // The frame's image leaves the graph: a "Present" pass reading it with Usage::Present, so what
  // outside code does with it next (blit, HUD, readback) sees the last shader stores.
  void present(TextureHandle h);
  Blackboard& blackboard() { return blackboard_; }

  void compile(); // throws RenderGraphError listing every declaration error
  void execute(); // compiles first if needed
  void dumpGraphviz(std::ostream& out) const;

  // Introspection (after compile) for tests, the HUD and --dump-graph.
  bool isCulled(std::string_view pass) const;
  GLbitfield barriersBefore(std::string_view pass) const;
  std::vector<std::string> executionOrder() const;
  std::uint32_t physicalId(TextureHandle h) const;
  std::uint32_t physicalId(BufferHandle h) const;
  std::pair<int, int> lifetime(TextureHandle h) const; // first/last execution position, -1 if unused
  std::size_t passCount() const { return passes_.size(); }

private:
  friend class PassBuilder;
  friend class PassResources;
  friend class PassBindCheck;

  struct PassCallback {
    virtual ~PassCallback() = default;
    virtual void run(PassResources& resources) = 0;
  };
  template <class Data, class Exec> struct TypedPass final : PassCallback {
    template <class E> explicit TypedPass(E&& e) : exec(std::forward<E>(e)) {}
    void run(PassResources& resources) override { exec(std::as_const(data), resources); }
    Data data{};
    Exec exec;
  };

  struct Access {
    std::uint32_t version;
    Usage usage;
    Subresource mips{};
  };
  struct PassNode {
    std::string name;
    std::unique_ptr<PassCallback> callback;
    std::vector<Access> accesses;      // explicit reads and writes, with usages
    std::vector<std::uint32_t> deps;   // versions this pass needs (reads + the versions it overwrites)
    std::vector<std::uint32_t> writes; // versions it produces
    bool sideEffect = false;
    bool culled = false;
    int refCount = 0;
    int statsIndex = -1;
    GLbitfield barriers = 0;
  };
  struct ResourceNode {
    std::string name;
    ResourceKind kind = ResourceKind::Texture;
    bool imported = false;
    TextureDesc texture{};
    BufferDesc buffer{};
    std::uint32_t physicalId = 0;
    std::uint32_t latestVersion = 0;
    int poolSlot = -1;
    int aliasOf = -1; // resource that held the same pooled object earlier this frame
    int first = -1;
    int last = -1;
  };
  struct VersionNode {
    std::uint32_t resource;
    std::uint32_t version;
    int producer = -1;
    int nextWriter = -1; // pass producing version + 1
    int refCount = 0;
  };

  int beginPass(std::string_view name, std::unique_ptr<PassCallback> callback);
  std::uint32_t addResource(ResourceNode node);
  int resolve(std::uint32_t index, std::uint32_t epoch, ResourceKind kind, int pass, std::string_view op);
  std::uint32_t declareRead(int pass, std::uint32_t index, std::uint32_t epoch, ResourceKind kind, Usage u,
                            Subresource mips);
  std::uint32_t declareWrite(int pass, std::uint32_t index, std::uint32_t epoch, ResourceKind kind, Usage u,
                             Subresource mips);
  const ResourceNode& resourceOf(std::uint32_t index, std::uint32_t epoch, ResourceKind kind) const;
  void fail(std::string message) { errors_.push_back(std::move(message)); }
  const ResourceNode& resourceFor(int pass, std::uint32_t index, std::uint32_t epoch,
                                  ResourceKind kind) const;
  const PassNode& passNamed(std::string_view name) const;
  std::string passLabel(int pass) const;

  void cull();
  void order();
  void assignLifetimesAndMemory();
  void deriveBarriers();

  GraphRuntime& runtime_;
  std::uint32_t epoch_;
  std::vector<PassNode> passes_;
  std::vector<ResourceNode> resources_;
  std::vector<VersionNode> versions_;
  std::vector<int> order_;
  std::vector<std::string> errors_;
  struct Carry {
    ResourceKind kind;
    std::uint32_t id;
    std::vector<CarriedHazard> hazards;
  };
  std::vector<Carry> carryOut_; // computed by deriveBarriers, handed to the runtime by execute()
  Blackboard blackboard_;
  bool compiled_ = false;
};

} // namespace terranaut::render_graph
