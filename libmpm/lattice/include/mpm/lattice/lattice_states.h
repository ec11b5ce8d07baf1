#pragma once
// The search states of a lattice, as keys: packed (Lattice::encode, the configuration and
// the previous action in 64 bits) when the lattice packs, interned otherwise (or when told
// to: tests compare the two forms on small lattices).
//
// Interned (SMPL's split: the graph interns states, the search indexes them): every
// configuration met is stored once, in order of first sight, as one row of an arena, each
// joint's value above its lowest in as few bytes as the widest joint's range needs (1 at
// up to 256 values a joint, 2 up to 65536, else 4); an open-addressing hash table of 8-byte
// slots (a row index and 32 hash bits, at most half full) maps a configuration to its
// row. A state's key is its row's index shifted left by kActionBits, the previous action in
// the bits below: a configuration's key with no action is its index times 128, and the
// index is what the lattice problem gives the search (SearchProblem::indexesStates).
//
// Memory per configuration: its row (dof bytes at 256 units), and 16 to 32 bytes of slots.
// Not thread-safe: one search (or one planner's two directions, in turns) at a time.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "mpm/lattice/lattice.h"
#include "mpm/search/hash_slots.h"

namespace mpm {

class LatticeStates {
 public:
  /// Bits of an interned key below the row index: the previous action, up to
  /// Lattice::noAction() of kMaxJoints joints (64).
  static constexpr int kActionBits = 7;
  /// Rows an interned table holds at most: their indices, times 128, stay below 2^64, and
  /// the search's nodes are numbered by 32-bit indices.
  static constexpr std::size_t kMaxRows = 0xfffffffeu;

  /// Interned if `intern` or if the lattice does not pack (Lattice::packs()).
  LatticeStates(const Lattice& lattice, bool intern);
  LatticeStates(const LatticeStates&) = delete;
  LatticeStates& operator=(const LatticeStates&) = delete;

  const Lattice& lattice() const { return lattice_; }
  bool interned() const { return interned_; }

  /// The key of `config` (on the lattice) reached by `action` (0 .. noAction()), interning
  /// the configuration if it is new.
  StateKey key(const int* config, int action) {
    if (!interned_) return lattice_.encode(config, action);
    return static_cast<StateKey>(intern(config)) << kActionBits | static_cast<StateKey>(action);
  }
  StateKey key(const LatticeConfig& config, int action) { return key(config.data(), action); }
  void configuration(StateKey key, int* config) const {
    if (!interned_) {
      lattice_.decode(key, config);
    } else {
      unpack(row(rowOf(key)), config);
    }
  }
  LatticeConfig configuration(StateKey key) const;
  int previousAction(StateKey key) const {
    return interned_ ? static_cast<int>(key & kActionMask) : lattice_.previousAction(key);
  }
  /// The key with the previous action cleared: identifies the configuration alone.
  StateKey configurationKey(StateKey key) const {
    return interned_ ? key & ~kActionMask : lattice_.configurationKey(key);
  }

  /// Interned only: the row of `config`, appended if new (`inserted` says which).
  std::uint32_t intern(const int* config, bool& inserted);
  std::uint32_t intern(const int* config) {
    bool inserted = false;
    return intern(config, inserted);
  }
  /// Interned only: the row index of a key, and back (with no action).
  static std::uint32_t rowOf(StateKey key) {
    return static_cast<std::uint32_t>(key >> kActionBits);
  }
  static StateKey keyOfRow(std::uint32_t row) { return StateKey{row} << kActionBits; }
  /// Interned only: the configuration of row `index`.
  void rowConfiguration(std::uint32_t index, int* config) const { unpack(row(index), config); }
  /// Starts loading the slot intern(config) will read first.
  void prefetch(const int* config);

  /// Configurations interned (0 if packed).
  std::size_t size() const { return rows_; }
  /// Bytes of the rows (by chunks) and the slots (by capacity); 0 if packed.
  std::size_t bytes() const;
  /// At most how much bytes() grows when `extra` more rows are interned: a new chunk of
  /// rows, and a doubling of the slots (old and new at once).
  std::size_t growthBytes(std::size_t extra) const;
  /// Bytes of one configuration's row.
  std::size_t rowBytes() const { return row_bytes_; }

 private:
  static constexpr StateKey kActionMask = (StateKey{1} << kActionBits) - 1;
  static constexpr std::uint32_t kNone = HashSlot::kEmpty;
  using Slot = HashSlot;

  const unsigned char* row(std::uint32_t index) const {
    return chunks_[index >> chunk_shift_].get() + (index & chunk_mask_) * row_bytes_;
  }
  /// Writes config's row into `out` (row_bytes_ bytes).
  void pack(const int* config, unsigned char* out) const;
  void unpack(const unsigned char* in, int* config) const;
  std::uint64_t hashRow(const unsigned char* in) const;
  void grow();

  const Lattice& lattice_;
  bool interned_;
  int width_ = 1;  ///< bytes a joint
  std::size_t row_bytes_ = 0;
  std::vector<int> min_;
  std::vector<unsigned char> scratch_;  ///< the row being looked up
  /// Rows in chunks of 2^chunk_shift_ rows (about 2 MiB) that never move.
  std::vector<std::unique_ptr<unsigned char[]>> chunks_;
  int chunk_shift_ = 0;
  std::size_t chunk_mask_ = 0;
  std::size_t rows_ = 0;
  HashSlots slots_;
  std::size_t mask_ = 0;
};

}  // namespace mpm
