#include "backend/gl/fallback_backend.hpp"

namespace vitrail {
namespace {

class FallbackBackend final : public Backend {
public:
  FallbackBackend(std::unique_ptr<Backend> primary, std::unique_ptr<Backend> fallback,
                  std::function<void(const std::string&)> warn)
      : primary_(std::move(primary)), fallback_(std::move(fallback)), warn_(std::move(warn)) {}

  std::string name() const override { return active().name(); }
  std::string description() const override { return active().description(); }

  Status load(const PreparedMap& map) override {
    map_ = &map;
    if (primary_) {
      Status s = primary_->load(map);
      if (s.ok()) return s;
      give_up(s.error(), "loading the map");
    }
    return fallback_->load(map);
  }

  Status render(const FrameConstants& frame, LinearRGB& out) override {
    if (primary_) {
      Status s = primary_->render(frame, out);
      if (s.ok()) return s;
      give_up(s.error(), "rendering");
      if (!map_) return Error::runtime("back end", "render() before load()");
      VT_TRY(fallback_->load(*map_));
    }
    return fallback_->render(frame, out); // overwrites whatever the failed pass left in out
  }

  Status render_physical(const FrameConstants& frame, const PhysicalConstants& constants,
                         LinearRGB& out) override {
    if (primary_) {
      Status s = primary_->render_physical(frame, constants, out);
      if (s.ok()) return s;
      give_up(s.error(), "rendering");
      if (!map_) return Error::runtime("back end", "render() before load()");
      VT_TRY(fallback_->load(*map_));
    }
    return fallback_->render_physical(frame, constants, out);
  }

private:
  const Backend& active() const { return primary_ ? *primary_ : *fallback_; }

  void give_up(const Error& e, const char* while_doing) {
    const std::string from = primary_->name(), to = fallback_->name();
    if (warn_)
      warn_("the " + from + " back end failed while " + while_doing + " (" + e.what() +
            "); falling back to the " + to + " back end");
    primary_.reset(); // frees the GL objects and the context now, not at exit
  }

  std::unique_ptr<Backend> primary_;
  std::unique_ptr<Backend> fallback_;
  std::function<void(const std::string&)> warn_;
  const PreparedMap* map_ = nullptr;
};

} // namespace

std::unique_ptr<Backend> make_fallback_backend(std::unique_ptr<Backend> primary,
                                               std::unique_ptr<Backend> fallback,
                                               std::function<void(const std::string&)> warn) {
  return std::make_unique<FallbackBackend>(std::move(primary), std::move(fallback),
                                           std::move(warn));
}

} // namespace vitrail
