#include "app/explorer/embree_tracers.h"

namespace accelscope {

namespace {

constexpr const char* kSingle = "embree";
constexpr const char* kPackets8 = "embree8";

class EmbreeTracer final : public ExternalTracer {
  public:
    EmbreeTracer(std::shared_ptr<const EmbreeReference> ref, bool packets8)
        : ref_(std::move(ref)), packets8_(packets8) {}
    void closest_batch(const Ray* rays, Hit* hits, size_t n) const override {
        if (packets8_)
            ref_->closest_batch8(rays, hits, n);
        else
            ref_->closest_batch(rays, hits, n);
    }
    std::string kernel() const override {
        return packets8_ ? "embree rtcIntersect8" : "embree rtcIntersect1";
    }

  private:
    std::shared_ptr<const EmbreeReference> ref_;
    bool packets8_;
};

}  // namespace

std::vector<std::string> EmbreeTracers::names() {
    std::vector<std::string> v;
    if (!embree_available()) return v;
    v.emplace_back(kSingle);
    if (EmbreeReference::packets8_supported()) v.emplace_back(kPackets8);
    return v;
}

bool EmbreeTracers::is_name(const std::string& name) {
    return name == kSingle || name == kPackets8;
}

std::string EmbreeTracers::unavailable(const std::string& name) {
    if (!is_name(name)) return "'" + name + "' is not an Embree tracer (embree, embree8)";
    if (!embree_available())
        return name + ": this build has no Embree (install libembree-dev and rebuild)";
    if (name == kPackets8 && !EmbreeReference::packets8_supported())
        return name +
               ": rtcIntersect8 needs AVX2, which this CPU lacks (embree traces one ray "
               "at a time)";
    return "";
}

std::shared_ptr<const ExternalTracer> EmbreeTracers::get(const std::string& name,
                                                         std::string& error) {
    if (error = unavailable(name); !error.empty()) return nullptr;
    if (!ref_) {
        std::unique_ptr<EmbreeReference> ref = EmbreeReference::create(scene_, error);
        if (!ref) return nullptr;
        ref_ = std::move(ref);
        single_ = std::make_shared<EmbreeTracer>(ref_, false);
        packets8_ = std::make_shared<EmbreeTracer>(ref_, true);
    }
    return name == kPackets8 ? packets8_ : single_;
}

}  // namespace accelscope
