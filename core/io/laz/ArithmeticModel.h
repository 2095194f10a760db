#pragma once
// The adaptive models of LASzip's arithmetic coder (after Amir Said's FastAC, as the LASzip paper
// and its specification describe it): symbol counts rescaled into a cumulative distribution every
// few symbols. Encoder and decoder update a model identically after every symbol, which is what
// keeps the two in step; the decoder alone keeps a look-up table that speeds up the search.

#include <cstdint>
#include <vector>

namespace lidarscope::core::io::laz {

// The coder's interval limits and the models' precision (fixed by the format).
constexpr std::uint32_t kMinLength = 0x01000000U;  ///< renormalise below this
constexpr std::uint32_t kMaxLength = 0xFFFFFFFFU;
constexpr unsigned kBitLengthShift = 13;  ///< bit probabilities in 1/8192
constexpr std::uint32_t kBitMaxCount = 1U << kBitLengthShift;
constexpr unsigned kSymbolLengthShift = 15;  ///< symbol distributions in 1/32768
constexpr std::uint32_t kSymbolMaxCount = 1U << kSymbolLengthShift;

/// Adaptive model of one of `symbols` (2..2048) values.
class ArithmeticModel {
 public:
  /// withDecoderTable: keep the table that lets the decoder find a symbol in one look-up; a
  /// model used for decoding must have one (ArithmeticDecoder relies on it), an encoder's has none.
  ArithmeticModel(unsigned symbols, bool withDecoderTable);

  /// Back to the initial state (every count one), as at the start of a chunk.
  void reset();
  /// Rescales the counts into the distribution; called when symbolsUntilUpdate reaches zero.
  void update();

  unsigned symbols() const noexcept { return m_symbols; }

  // Read and written by the coders' inner loops.
  std::uint32_t* distribution = nullptr;  ///< cumulative, in 1/32768, symbols() entries
  std::uint32_t* symbolCount = nullptr;   ///< symbols() entries
  std::uint32_t* decoderTable = nullptr;  ///< tableSize + 2 entries, or null
  unsigned lastSymbol = 0;
  unsigned tableShift = 0;
  unsigned lastDecoded = 0;  ///< the decoder's first guess for the next symbol (not in the format)
  std::uint32_t symbolsUntilUpdate = 0;

 private:
  unsigned m_symbols = 0;
  unsigned m_tableSize = 0;
  std::uint32_t m_totalCount = 0;
  std::uint32_t m_updateCycle = 0;
  std::vector<std::uint32_t> m_storage;

 public:
  ArithmeticModel(const ArithmeticModel& other);
  ArithmeticModel& operator=(const ArithmeticModel& other);
  ArithmeticModel(ArithmeticModel&& other) noexcept;
  ArithmeticModel& operator=(ArithmeticModel&& other) noexcept;
  ~ArithmeticModel() = default;

 private:
  void bindPointers() noexcept;
  template <class Source>
  void takeState(Source&& other);
};

/// Adaptive model of one bit.
class ArithmeticBitModel {
 public:
  ArithmeticBitModel() { reset(); }
  void reset() noexcept;
  void update() noexcept;

  std::uint32_t bit0Probability = 0;  ///< in 1/8192
  std::uint32_t bit0Count = 0;
  std::uint32_t bitsUntilUpdate = 0;

 private:
  std::uint32_t m_bitCount = 0;
  std::uint32_t m_updateCycle = 0;
};

/// A model created only when a context first needs it: LASzip keeps one model per previous value
/// of a byte (256 of them for each of several fields), and most are never used in a chunk.
class LazyModels {
 public:
  LazyModels(std::size_t count, unsigned symbols, bool withDecoderTable)
      : m_symbols(symbols), m_withTable(withDecoderTable), m_models(count) {}
  /// Forgets every model (the next use starts it fresh).
  void reset() noexcept {
    for (auto& slot : m_models) {
      slot.ready = false;
    }
  }
  ArithmeticModel& operator[](std::size_t context) {
    Slot& slot = m_models[context];
    if (!slot.ready) {
      if (slot.model.empty()) {
        slot.model.emplace_back(m_symbols, m_withTable);
      } else {
        slot.model.front().reset();
      }
      slot.ready = true;
    }
    return slot.model.front();
  }

 private:
  struct Slot {
    std::vector<ArithmeticModel> model;  // empty until first used; kept across resets
    bool ready = false;
  };
  unsigned m_symbols;
  bool m_withTable;
  std::vector<Slot> m_models;
};

}  // namespace lidarscope::core::io::laz
