#pragma once
// Owning handle of one Cyclone DDS entity (participant, topic, reader, writer, waitset,
// condition): deleted with its children when the owner goes out of scope. Move-only.
#include <dds/dds.h>

#include <utility>

namespace tcf::dds {

class Entity {
 public:
  Entity() = default;
  explicit Entity(dds_entity_t handle) : handle_(handle) {}
  ~Entity() { reset(); }
  Entity(const Entity&) = delete;
  Entity& operator=(const Entity&) = delete;
  Entity(Entity&& other) noexcept : handle_(std::exchange(other.handle_, 0)) {}
  Entity& operator=(Entity&& other) noexcept {
    if (this != &other) {
      reset();
      handle_ = std::exchange(other.handle_, 0);
    }
    return *this;
  }

  dds_entity_t get() const { return handle_; }
  explicit operator bool() const { return handle_ > 0; }

  /// Deletes the entity (and, as Cyclone does, every entity it contains).
  void reset() {
    if (handle_ > 0) dds_delete(handle_);
    handle_ = 0;
  }

 private:
  dds_entity_t handle_ = 0;
};

}  // namespace tcf::dds
