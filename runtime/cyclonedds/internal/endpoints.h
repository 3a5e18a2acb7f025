// Cyclone DDS writers and readers behind transport::Writer / Reader, one
// template for every message type: Wire<Msg> is the idlc-generated C struct
// and convert.h provides to_wire / from_wire for the pair. wait_for_matched()
// is the interface's polling default.
#pragma once

#include <chrono>
#include <cstdint>
#include <set>
#include <type_traits>
#include <vector>

#include "runtime/cyclonedds/internal/convert.h"
#include "runtime/cyclonedds/internal/entity.h"
#include "runtime/cyclonedds/internal/senders.h"

namespace swarmrl::cyclonedds {

// A zero-initialised wire sample whose contents Cyclone allocates while
// deserializing into it (and reuses for the next sample); freed with the
// type's descriptor.
template <class Sample>
class ScratchSample {
 public:
  ScratchSample() = default;
  ScratchSample(const ScratchSample&) = delete;
  ScratchSample& operator=(const ScratchSample&) = delete;
  ~ScratchSample() { dds_sample_free(&sample_, descriptor(sample_), DDS_FREE_CONTENTS); }
  Sample* get() { return &sample_; }

 private:
  Sample sample_{};
};

template <class Msg>
class CycloneWriter final : public transport::Writer<Msg> {
 public:
  explicit CycloneWriter(Entity writer) : writer_(std::move(writer)) {}

  bool write(const Msg& sample) override {
    Wire<Msg> wire{};
    to_wire(sample, wire);
    // Blocks up to the reliability max_blocking_time when the history is
    // full of unacknowledged samples, then returns DDS_RETCODE_TIMEOUT.
    return dds_write(writer_.get(), &wire) == DDS_RETCODE_OK;
  }

  int matched() const override {
    dds_publication_matched_status_t status{};
    if (dds_get_publication_matched_status(writer_.get(), &status) != DDS_RETCODE_OK) return 0;
    return static_cast<int>(status.current_count);
  }

 private:
  Entity writer_;
};

// `Base` is transport::Reader<Msg> or a subclass of it (ActorStatusReader).
template <class Msg, class Base = transport::Reader<Msg>>
class CycloneReader : public Base {
 public:
  CycloneReader(dds_entity_t participant, Entity reader) : reader_(std::move(reader)) {
    condition_ = Entity(check_entity(dds_create_readcondition(reader_.get(), DDS_ANY_STATE),
                                     "creating a read condition"));
    waitset_ = Entity(check_entity(dds_create_waitset(participant), "creating a waitset"));
    const dds_return_t rc = dds_waitset_attach(waitset_.get(), condition_.get(), 0);
    if (rc != DDS_RETCODE_OK)
      throw transport::TransportError(dds_error("attaching a read condition", rc));
  }

  bool take(Msg& out, std::chrono::milliseconds timeout) override {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    for (;;) {
      if (take_one(out)) return true;
      const auto left = deadline - std::chrono::steady_clock::now();
      if (left <= std::chrono::steady_clock::duration::zero()) return false;
      const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(left).count();
      (void)dds_waitset_wait(waitset_.get(), nullptr, 0, static_cast<dds_duration_t>(ns));
    }
  }

  // Weights: the matched writers whose weights it took (transport.h).
  int matched() const override {
    if constexpr (std::is_same_v<Msg, transport::PolicyWeights>) {
      return senders_.matched(reader_.get());
    } else {
      dds_subscription_matched_status_t status{};
      if (dds_get_subscription_matched_status(reader_.get(), &status) != DDS_RETCODE_OK) return 0;
      return static_cast<int>(status.current_count);
    }
  }

 protected:
  // Sees every sample taken or scanned, valid or not (instance-state changes).
  virtual void observe(const dds_sample_info_t& /*info*/, const Wire<Msg>& /*sample*/) {}

  [[nodiscard]] dds_entity_t reader() const { return reader_.get(); }
  Wire<Msg>* scratch() { return scratch_.get(); }

 private:
  // Takes samples until one with data is converted into `out`; false when
  // none is left. Cyclone deserializes into scratch_, reusing its sequence
  // buffers from one sample to the next (no allocation once they are big
  // enough). Not on loan: with 0.10.2, taking an invalid (key-only) sample
  // on loan after valid ones corrupted memory (seen in the lost-actor test).
  bool take_one(Msg& out) {
    for (;;) {
      void* samples[1] = {scratch_.get()};
      dds_sample_info_t infos[1];
      const dds_return_t n = dds_take(reader_.get(), samples, infos, 1, 1);
      if (n <= 0) return false;
      observe(infos[0], *scratch_.get());
      if (infos[0].valid_data) {
        if constexpr (std::is_same_v<Msg, transport::PolicyWeights>) {
          senders_.heard(infos[0].publication_handle);
        }
        from_wire(*scratch_.get(), out);
        return true;
      }
    }
  }

  // Declared parent first: destroyed in reverse, waitset before condition.
  Entity reader_;
  Entity condition_;
  Entity waitset_;
  ScratchSample<Wire<Msg>> scratch_;
  mutable Senders senders_;  // weights only
};

// A keyed liveliness topic (actor_status, uav_health): an instance (id) whose
// writers are all gone (killed process, expired liveliness lease, deleted
// writer) becomes NOT_ALIVE; Cyclone then delivers an invalid sample
// carrying the key. Each loss is reported once, until the id is alive again.
// `Base`: the interface (transport::ActorStatusReader, UavHealthReader).
template <class Msg, class Base>
class CycloneLivelinessReader final : public CycloneReader<Msg, Base> {
 public:
  using CycloneReader<Msg, Base>::CycloneReader;

  std::vector<std::int32_t> take_lost() override {
    scan_not_alive();
    std::vector<std::int32_t> lost;
    lost.swap(pending_lost_);
    return lost;
  }

 protected:
  void observe(const dds_sample_info_t& info, const Wire<Msg>& sample) override {
    const std::int32_t id = wire_key(sample);
    if (info.instance_state == DDS_IST_ALIVE) {
      if (info.valid_data) reported_.erase(id);
      return;
    }
    if (reported_.insert(id).second) pending_lost_.push_back(id);
  }

 private:
  // Reads (without taking, so take() still returns them) the not yet read
  // samples of instances that are no longer alive; reading marks them read,
  // so each is seen once here.
  void scan_not_alive() {
    const std::uint32_t mask = DDS_NOT_READ_SAMPLE_STATE | DDS_ANY_VIEW_STATE |
                               DDS_NOT_ALIVE_DISPOSED_INSTANCE_STATE |
                               DDS_NOT_ALIVE_NO_WRITERS_INSTANCE_STATE;
    for (;;) {
      void* samples[1] = {this->scratch()};
      dds_sample_info_t infos[1];
      if (dds_read_mask(this->reader(), samples, infos, 1, 1, mask) <= 0) return;
      observe(infos[0], *this->scratch());
    }
  }

  std::set<std::int32_t> reported_;
  std::vector<std::int32_t> pending_lost_;
};

}  // namespace swarmrl::cyclonedds
