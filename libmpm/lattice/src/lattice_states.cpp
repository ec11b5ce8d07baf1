#include "mpm/lattice/lattice_states.h"

#include <cassert>
#include <cstring>
#include <limits>
#include <stdexcept>

#include "mpm/search/hash_slots.h"

namespace mpm {
namespace {

constexpr std::size_t kChunkBytes = std::size_t{2} << 20;

}  // namespace

LatticeStates::LatticeStates(const Lattice& lattice, bool intern)
    : lattice_(lattice), interned_(intern || !lattice.packs()) {
  if (!interned_) return;
  std::int64_t widest = 0;
  for (std::size_t i = 0; i < lattice_.dof(); ++i) {
    min_.push_back(lattice_.minIndex(i));
    widest = std::max<std::int64_t>(widest, std::int64_t{lattice_.maxIndex(i)} - min_.back());
  }
  width_ = widest <= 0xff ? 1 : widest <= 0xffff ? 2 : 4;
  row_bytes_ = lattice_.dof() * static_cast<std::size_t>(width_);
  scratch_.assign(row_bytes_, 0);
  while ((std::size_t{2} << chunk_shift_) * row_bytes_ <= kChunkBytes) ++chunk_shift_;
  chunk_mask_ = (std::size_t{1} << chunk_shift_) - 1;
  slots_.assign(std::size_t{1} << 12, Slot{kNone, 0});
  mask_ = slots_.size() - 1;
}

LatticeConfig LatticeStates::configuration(StateKey key) const {
  LatticeConfig config(lattice_.dof());
  configuration(key, config.data());
  return config;
}

void LatticeStates::pack(const int* config, unsigned char* out) const {
  const std::size_t dof = min_.size();
  if (width_ == 1) {
    for (std::size_t i = 0; i < dof; ++i) out[i] = static_cast<unsigned char>(config[i] - min_[i]);
    return;
  }
  for (std::size_t i = 0; i < dof; ++i) {
    const auto v = static_cast<std::uint32_t>(config[i] - min_[i]);
    if (width_ == 2) {
      const auto w = static_cast<std::uint16_t>(v);
      std::memcpy(out + 2 * i, &w, 2);
    } else {
      std::memcpy(out + 4 * i, &v, 4);
    }
  }
}

void LatticeStates::unpack(const unsigned char* in, int* config) const {
  const std::size_t dof = min_.size();
  if (width_ == 1) {
    for (std::size_t i = 0; i < dof; ++i) config[i] = static_cast<int>(in[i]) + min_[i];
    return;
  }
  for (std::size_t i = 0; i < dof; ++i) {
    if (width_ == 2) {
      std::uint16_t w;
      std::memcpy(&w, in + 2 * i, 2);
      config[i] = static_cast<int>(w) + min_[i];
    } else {
      std::uint32_t v;
      std::memcpy(&v, in + 4 * i, 4);
      config[i] = static_cast<int>(static_cast<std::int64_t>(v) + min_[i]);
    }
  }
}

std::uint64_t LatticeStates::hashRow(const unsigned char* in) const {
  std::uint64_t h = row_bytes_;
  std::size_t i = 0;
  for (; i + 8 <= row_bytes_; i += 8) {
    std::uint64_t word;
    std::memcpy(&word, in + i, 8);
    h = mixBits(h ^ word);
  }
  if (i < row_bytes_) {
    std::uint64_t word = 0;
    std::memcpy(&word, in + i, row_bytes_ - i);
    h = mixBits(h ^ word);
  }
  return h;
}

void LatticeStates::prefetch(const int* config) {
  pack(config, scratch_.data());
  __builtin_prefetch(&slots_[static_cast<std::size_t>(hashRow(scratch_.data())) & mask_]);
}

std::uint32_t LatticeStates::intern(const int* config, bool& inserted) {
  assert(interned_);
  pack(config, scratch_.data());
  const std::uint64_t hash = hashRow(scratch_.data());
  const auto tag = static_cast<std::uint32_t>(hash);
  std::size_t i = static_cast<std::size_t>(hash) & mask_;
  while (true) {
    const Slot& slot = slots_[i];
    if (slot.index == kNone) break;
    if (slot.tag == tag && std::memcmp(row(slot.index), scratch_.data(), row_bytes_) == 0) {
      inserted = false;
      return slot.index;
    }
    i = (i + 1) & mask_;
  }
  if (rows_ >= kMaxRows) throw std::length_error("LatticeStates: more than 2^32 - 2 states");
  inserted = true;
  const auto index = static_cast<std::uint32_t>(rows_);
  if ((rows_ & chunk_mask_) == 0) {
    chunks_.emplace_back(new unsigned char[(chunk_mask_ + 1) * row_bytes_]);
  }
  std::memcpy(chunks_.back().get() + (rows_ & chunk_mask_) * row_bytes_, scratch_.data(),
              row_bytes_);
  ++rows_;
  if (2 * rows_ > slots_.size()) {
    grow();
    i = static_cast<std::size_t>(hash) & mask_;
    while (slots_[i].index != kNone) i = (i + 1) & mask_;
  }
  slots_[i] = Slot{index, tag};
  return index;
}

void LatticeStates::grow() {
  doubleSlots(slots_, mask_, [this](std::uint32_t index) { return hashRow(row(index)); });
}

std::size_t LatticeStates::bytes() const {
  if (!interned_) return 0;
  return chunks_.size() * (chunk_mask_ + 1) * row_bytes_ + slots_.capacity() * sizeof(Slot) +
         chunks_.capacity() * sizeof(chunks_[0]);
}

std::size_t LatticeStates::growthBytes(std::size_t extra) const {
  if (!interned_) return 0;
  const std::size_t rows_per_chunk = chunk_mask_ + 1;
  const std::size_t needed = (rows_ + extra + rows_per_chunk - 1) / rows_per_chunk;
  std::size_t add =
      needed > chunks_.size() ? (needed - chunks_.size()) * rows_per_chunk * row_bytes_ : 0;
  if (needed > chunks_.capacity()) add += 2 * needed * sizeof(chunks_[0]);
  if (2 * (rows_ + extra) > slots_.size()) add += 2 * slots_.size() * sizeof(Slot);
  return add;
}

}  // namespace mpm
