// RenderGraph declaration side: passes, imports, builder accesses with handle validation, the
// PassResources lookups and introspection. compile.cpp and execute.cpp hold the rest.
#include "render_graph/render_graph.h"

#include <algorithm>
#include <atomic>

namespace terranaut::render_graph {

namespace {
std::atomic<std::uint32_t> gNextEpoch{1};
const char* kindName(ResourceKind k) {
  return k == ResourceKind::Texture ? "texture" : "buffer";
}
} // namespace

GraphRuntime::GraphRuntime(Backend& backend, RuntimeOptions options)
    : backend_(backend), pool_(backend, options.poolMaxIdleFrames), timers_(backend, options.timerFrames),
      stats_(options.statsHistory), timing_(options.timing), bindGuard_(options.bindGuard),
      frameFences_(static_cast<std::size_t>(std::max(options.framesInFlight, 0)), 0u) {}

GraphRuntime::~GraphRuntime() {
  for (std::uint32_t f : frameFences_)
    if (f)
      backend_.destroyFence(f);
}

void GraphRuntime::paceFrame() {
  if (frameFences_.empty())
    return;
  if (std::uint32_t& f = frameFences_[fenceHead_]; f) {
    backend_.waitFence(f);
    backend_.destroyFence(f);
    f = 0;
  }
}

void GraphRuntime::endFrame() {
  if (frameFences_.empty())
    return;
  frameFences_[fenceHead_] = backend_.insertFence();
  fenceHead_ = (fenceHead_ + 1) % frameFences_.size();
}

const std::vector<CarriedHazard>* GraphRuntime::carried(ResourceKind kind, std::uint32_t id) const {
  auto it = carried_.find(key(kind, id));
  return it == carried_.end() ? nullptr : &it->second;
}
void GraphRuntime::carry(ResourceKind kind, std::uint32_t id, std::vector<CarriedHazard> hazards) {
  carried_[key(kind, id)] = std::move(hazards);
}
void GraphRuntime::forget(ResourceKind kind, std::uint32_t id) {
  carried_.erase(key(kind, id));
}
void GraphRuntime::coverCarried(GLbitfield bits) {
  for (auto& [k, hazards] : carried_)
    for (CarriedHazard& h : hazards) {
      h.storeCovered |= bits;
      h.accessCovered |= bits;
    }
}

RenderGraph::RenderGraph(GraphRuntime& runtime) : runtime_(runtime), epoch_(gNextEpoch.fetch_add(1)) {
  passes_.reserve(32);
  resources_.reserve(64);
  versions_.reserve(128);
}

RenderGraph::~RenderGraph() = default;

std::string RenderGraph::passLabel(int pass) const {
  return pass < 0 ? std::string("<import>") : "pass '" + passes_[static_cast<std::size_t>(pass)].name + "'";
}

int RenderGraph::beginPass(std::string_view name, std::unique_ptr<PassCallback> callback) {
  for (const PassNode& p : passes_)
    if (p.name == name)
      fail("duplicate pass name '" + std::string(name) + "' (pass statistics are keyed by name)");
  compiled_ = false;
  PassNode& node = passes_.emplace_back();
  node.name = name;
  node.callback = std::move(callback);
  return static_cast<int>(passes_.size() - 1);
}

std::uint32_t RenderGraph::addResource(ResourceNode node) {
  compiled_ = false;
  resources_.push_back(std::move(node));
  VersionNode& v = versions_.emplace_back();
  v.resource = static_cast<std::uint32_t>(resources_.size() - 1);
  v.version = 0;
  return static_cast<std::uint32_t>(versions_.size() - 1);
}

TextureHandle RenderGraph::importTexture(std::string_view name, const TextureDesc& desc, std::uint32_t glId) {
  ResourceNode r;
  r.name = name;
  r.kind = ResourceKind::Texture;
  r.imported = true;
  r.texture = desc;
  r.physicalId = glId;
  return {addResource(std::move(r)), epoch_};
}

BufferHandle RenderGraph::importBuffer(std::string_view name, const BufferDesc& desc, std::uint32_t glId) {
  ResourceNode r;
  r.name = name;
  r.kind = ResourceKind::Buffer;
  r.imported = true;
  r.buffer = desc;
  r.physicalId = glId;
  return {addResource(std::move(r)), epoch_};
}

TextureHandle RenderGraph::createTexture(std::string_view name, const TextureDesc& desc) {
  ResourceNode r;
  r.name = name;
  r.kind = ResourceKind::Texture;
  r.texture = desc;
  return {addResource(std::move(r)), epoch_};
}

BufferHandle RenderGraph::createBuffer(std::string_view name, const BufferDesc& desc) {
  ResourceNode r;
  r.name = name;
  r.kind = ResourceKind::Buffer;
  r.buffer = desc;
  return {addResource(std::move(r)), epoch_};
}

const RenderGraph::ResourceNode& RenderGraph::resourceOf(std::uint32_t index, std::uint32_t epoch,
                                                         ResourceKind kind) const {
  if (epoch != epoch_ || index >= versions_.size() || resources_[versions_[index].resource].kind != kind)
    throw RenderGraphError(std::string("desc(): unknown ") + kindName(kind) + " handle #" +
                           std::to_string(index));
  return resources_[versions_[index].resource];
}
const TextureDesc& RenderGraph::desc(TextureHandle h) const {
  return resourceOf(h.index, h.epoch, ResourceKind::Texture).texture;
}
const BufferDesc& RenderGraph::desc(BufferHandle h) const {
  return resourceOf(h.index, h.epoch, ResourceKind::Buffer).buffer;
}

void RenderGraph::present(TextureHandle h) {
  struct Data {};
  addPass<Data>(
      "Present",
      [&](PassBuilder& b, Data&) {
        b.read(h, Usage::Present);
        b.sideEffect();
      },
      [](const Data&, PassResources&) {});
}

// Returns the version node index, or -1 after recording why the handle is unusable.
int RenderGraph::resolve(std::uint32_t index, std::uint32_t epoch, ResourceKind kind, int pass,
                         std::string_view op) {
  std::string where = passLabel(pass) + ": " + std::string(op) + "(): ";
  if (index == TextureHandle::kInvalid) {
    fail(where + "invalid (default-constructed) " + kindName(kind) + " handle");
    return -1;
  }
  if (epoch != epoch_) {
    fail(where + kindName(kind) + " handle #" + std::to_string(index) +
         " belongs to another graph (kept from a previous frame?)");
    return -1;
  }
  if (index >= versions_.size() || resources_[versions_[index].resource].kind != kind) {
    fail(where + "unknown " + kindName(kind) + " handle #" + std::to_string(index));
    return -1;
  }
  const VersionNode& v = versions_[index];
  const ResourceNode& r = resources_[v.resource];
  if (v.version != r.latestVersion) {
    const VersionNode* newer = nullptr;
    for (const VersionNode& o : versions_)
      if (o.resource == v.resource && o.version == v.version + 1)
        newer = &o;
    fail(where + "stale handle of '" + r.name + "' (version " + std::to_string(v.version) + ", but " +
         (newer ? passLabel(newer->producer) : std::string("another pass")) + " already wrote version " +
         std::to_string(v.version + 1) + "): use the handle write() returned");
    return -1;
  }
  return static_cast<int>(index);
}

std::uint32_t RenderGraph::declareRead(int pass, std::uint32_t index, std::uint32_t epoch, ResourceKind kind,
                                       Usage u, Subresource mips) {
  compiled_ = false;
  int vi = resolve(index, epoch, kind, pass, "read");
  if (vi < 0)
    return index;
  VersionNode& v = versions_[static_cast<std::size_t>(vi)];
  const ResourceNode& r = resources_[v.resource];
  if (!usageFits(u, kind) || isWrite(u)) {
    fail(passLabel(pass) + ": read() of '" + r.name + "' with usage " + std::string(toString(u)) +
         ", which is not a " + kindName(kind) + " read usage");
    return index;
  }
  if (v.producer < 0 && !r.imported) {
    fail(passLabel(pass) + " reads '" + r.name + "' before any pass wrote it (read-before-write)");
    return index;
  }
  PassNode& p = passes_[static_cast<std::size_t>(pass)];
  p.accesses.push_back({static_cast<std::uint32_t>(vi), u, mips});
  bool known = false;
  for (std::uint32_t d : p.deps)
    known |= (d == static_cast<std::uint32_t>(vi));
  if (!known)
    p.deps.push_back(static_cast<std::uint32_t>(vi));
  return index;
}

std::uint32_t RenderGraph::declareWrite(int pass, std::uint32_t index, std::uint32_t epoch, ResourceKind kind,
                                        Usage u, Subresource mips) {
  compiled_ = false;
  int vi = resolve(index, epoch, kind, pass, "write");
  if (vi < 0)
    return TextureHandle::kInvalid;
  const std::uint32_t resource = versions_[static_cast<std::size_t>(vi)].resource;
  if (!usageFits(u, kind) || !isWrite(u)) {
    fail(passLabel(pass) + ": write() of '" + resources_[resource].name + "' with usage " +
         std::string(toString(u)) + ", which is not a " + kindName(kind) + " write usage");
    return TextureHandle::kInvalid;
  }
  PassNode& p = passes_[static_cast<std::size_t>(pass)];
  // Overwriting depends on the previous contents (load ops, partial writes) and orders WAW.
  int prevProducer = versions_[static_cast<std::size_t>(vi)].producer;
  if (prevProducer >= 0 && prevProducer != pass) {
    bool known = false;
    for (std::uint32_t d : p.deps)
      known |= (d == static_cast<std::uint32_t>(vi));
    if (!known)
      p.deps.push_back(static_cast<std::uint32_t>(vi));
  }
  versions_[static_cast<std::size_t>(vi)].nextWriter = pass;
  VersionNode& nv = versions_.emplace_back();
  nv.resource = resource;
  nv.version = ++resources_[resource].latestVersion;
  nv.producer = pass;
  const auto ni = static_cast<std::uint32_t>(versions_.size() - 1);
  p.accesses.push_back({ni, u, mips});
  p.writes.push_back(ni);
  return ni;
}

TextureHandle PassBuilder::create(std::string_view name, const TextureDesc& desc) {
  return graph_.createTexture(name, desc);
}
BufferHandle PassBuilder::create(std::string_view name, const BufferDesc& desc) {
  return graph_.createBuffer(name, desc);
}
TextureHandle PassBuilder::read(TextureHandle h, Usage usage, Subresource mips) {
  return {graph_.declareRead(pass_, h.index, h.epoch, ResourceKind::Texture, usage, mips), h.epoch};
}
BufferHandle PassBuilder::read(BufferHandle h, Usage usage) {
  return {graph_.declareRead(pass_, h.index, h.epoch, ResourceKind::Buffer, usage, {}), h.epoch};
}
TextureHandle PassBuilder::write(TextureHandle h, Usage usage, Subresource mips) {
  return {graph_.declareWrite(pass_, h.index, h.epoch, ResourceKind::Texture, usage, mips), graph_.epoch_};
}
BufferHandle PassBuilder::write(BufferHandle h, Usage usage) {
  return {graph_.declareWrite(pass_, h.index, h.epoch, ResourceKind::Buffer, usage, {}), graph_.epoch_};
}
const TextureDesc& PassBuilder::desc(TextureHandle h) const {
  return graph_.desc(h);
}
const BufferDesc& PassBuilder::desc(BufferHandle h) const {
  return graph_.desc(h);
}
void PassBuilder::sideEffect() {
  graph_.passes_[static_cast<std::size_t>(pass_)].sideEffect = true;
}

// Execute-time lookups: a pass may only resolve resources it declared, so a missing read() (and the
// ordering and barrier it would have produced) is an error instead of a silent race.
const RenderGraph::ResourceNode& RenderGraph::resourceFor(int pass, std::uint32_t index, std::uint32_t epoch,
                                                          ResourceKind kind) const {
  const PassNode& p = passes_[static_cast<std::size_t>(pass)];
  if (epoch != epoch_ || index >= versions_.size() || resources_[versions_[index].resource].kind != kind)
    throw RenderGraphError(passLabel(pass) + ": unknown " + kindName(kind) + " handle #" +
                           std::to_string(index));
  const std::uint32_t resource = versions_[index].resource;
  for (const Access& a : p.accesses)
    if (versions_[a.version].resource == resource)
      return resources_[resource];
  throw RenderGraphError(passLabel(pass) + " uses '" + resources_[resource].name +
                         "' in execute without declaring it in setup");
}

std::uint32_t PassResources::texture(TextureHandle h) const {
  return graph_.resourceFor(pass_, h.index, h.epoch, ResourceKind::Texture).physicalId;
}
std::uint32_t PassResources::buffer(BufferHandle h) const {
  return graph_.resourceFor(pass_, h.index, h.epoch, ResourceKind::Buffer).physicalId;
}
const TextureDesc& PassResources::desc(TextureHandle h) const {
  return graph_.resourceFor(pass_, h.index, h.epoch, ResourceKind::Texture).texture;
}
const BufferDesc& PassResources::desc(BufferHandle h) const {
  return graph_.resourceFor(pass_, h.index, h.epoch, ResourceKind::Buffer).buffer;
}
std::string_view PassResources::passName() const {
  return graph_.passes_[static_cast<std::size_t>(pass_)].name;
}

const RenderGraph::PassNode& RenderGraph::passNamed(std::string_view name) const {
  for (const PassNode& p : passes_)
    if (p.name == name)
      return p;
  throw RenderGraphError("no pass named '" + std::string(name) + "'");
}
bool RenderGraph::isCulled(std::string_view pass) const {
  return passNamed(pass).culled;
}
GLbitfield RenderGraph::barriersBefore(std::string_view pass) const {
  return passNamed(pass).barriers;
}
std::vector<std::string> RenderGraph::executionOrder() const {
  std::vector<std::string> names;
  for (int p : order_)
    names.push_back(passes_[static_cast<std::size_t>(p)].name);
  return names;
}
std::uint32_t RenderGraph::physicalId(TextureHandle h) const {
  if (h.epoch != epoch_ || h.index >= versions_.size())
    throw RenderGraphError("physicalId: unknown texture handle");
  return resources_[versions_[h.index].resource].physicalId;
}
std::uint32_t RenderGraph::physicalId(BufferHandle h) const {
  if (h.epoch != epoch_ || h.index >= versions_.size())
    throw RenderGraphError("physicalId: unknown buffer handle");
  return resources_[versions_[h.index].resource].physicalId;
}
std::pair<int, int> RenderGraph::lifetime(TextureHandle h) const {
  if (h.epoch != epoch_ || h.index >= versions_.size())
    throw RenderGraphError("lifetime: unknown texture handle");
  const ResourceNode& r = resources_[versions_[h.index].resource];
  return {r.first, r.last};
}

} // namespace terranaut::render_graph
