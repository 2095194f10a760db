#include "core/io/laz/ArithmeticModel.h"

#include <stdexcept>
#include <string>
#include <utility>

namespace lidarscope::core::io::laz {

ArithmeticModel::ArithmeticModel(unsigned symbols, bool withDecoderTable) : m_symbols(symbols) {
  if (symbols < 2 || symbols > 2048) {
    throw std::invalid_argument("arithmetic model of " + std::to_string(symbols) +
                                " symbols (2-2048 allowed)");
  }
  lastSymbol = symbols - 1;
  if (withDecoderTable) {
    // The table is the decoder's own (the format does not fix it): up to four entries per
    // symbol leave the bisection after it a step or none, where LASzip's quarter entry per
    // symbol leaves several, each a dependent load on the coder's critical path. At most 2^9
    // entries: the quotient it is indexed by can pass 2^15 by up to 63, which must still land
    // on the table's last two entries.
    constexpr unsigned kMaxTableBits = 9;
    unsigned tableBits = 3;
    while (4 * symbols > (1U << tableBits) && tableBits < kMaxTableBits) {
      ++tableBits;
    }
    m_tableSize = 1U << tableBits;
    tableShift = kSymbolLengthShift - tableBits;
  }
  m_storage.assign(2 * static_cast<std::size_t>(symbols) + (m_tableSize ? m_tableSize + 2 : 0), 0);
  bindPointers();
  reset();
}

void ArithmeticModel::bindPointers() noexcept {
  distribution = m_storage.data();
  symbolCount = distribution + m_symbols;
  decoderTable = m_tableSize ? symbolCount + m_symbols : nullptr;
}

// Copies and moves re-point the three arrays at the new storage.
template <class Source>
void ArithmeticModel::takeState(Source&& other) {
  lastSymbol = other.lastSymbol;
  tableShift = other.tableShift;
  lastDecoded = other.lastDecoded;
  symbolsUntilUpdate = other.symbolsUntilUpdate;
  m_symbols = other.m_symbols;
  m_tableSize = other.m_tableSize;
  m_totalCount = other.m_totalCount;
  m_updateCycle = other.m_updateCycle;
  m_storage = std::forward<Source>(other).m_storage;
  bindPointers();
}

ArithmeticModel::ArithmeticModel(const ArithmeticModel& other) { takeState(other); }
ArithmeticModel::ArithmeticModel(ArithmeticModel&& other) noexcept { takeState(std::move(other)); }
ArithmeticModel& ArithmeticModel::operator=(const ArithmeticModel& other) {
  if (this != &other) {
    takeState(other);
  }
  return *this;
}
ArithmeticModel& ArithmeticModel::operator=(ArithmeticModel&& other) noexcept {
  takeState(std::move(other));
  return *this;
}

void ArithmeticModel::reset() {
  for (unsigned k = 0; k < m_symbols; ++k) {
    symbolCount[k] = 1;
  }
  m_totalCount = 0;
  m_updateCycle = m_symbols;
  lastDecoded = 0;
  update();
  symbolsUntilUpdate = m_updateCycle = (m_symbols + 6) >> 1;
}

void ArithmeticModel::update() {
  // Halve the counts when their total would pass the precision of the distribution.
  if ((m_totalCount += m_updateCycle) > kSymbolMaxCount) {
    m_totalCount = 0;
    for (unsigned n = 0; n < m_symbols; ++n) {
      m_totalCount += (symbolCount[n] = (symbolCount[n] + 1) >> 1);
    }
  }
  const std::uint32_t scale = 0x80000000U / m_totalCount;
  std::uint32_t sum = 0;
  if (decoderTable == nullptr) {
    for (unsigned k = 0; k < m_symbols; ++k) {
      distribution[k] = (scale * sum) >> (31 - kSymbolLengthShift);
      sum += symbolCount[k];
    }
  } else {
    unsigned s = 0;
    for (unsigned k = 0; k < m_symbols; ++k) {
      distribution[k] = (scale * sum) >> (31 - kSymbolLengthShift);
      sum += symbolCount[k];
      const unsigned w = distribution[k] >> tableShift;
      while (s < w) {
        decoderTable[++s] = k - 1;
      }
    }
    decoderTable[0] = 0;
    while (s <= m_tableSize) {
      decoderTable[++s] = m_symbols - 1;
    }
  }
  // Update less often as the statistics settle.
  m_updateCycle = (5 * m_updateCycle) >> 2;
  const std::uint32_t maxCycle = (m_symbols + 6) << 3;
  if (m_updateCycle > maxCycle) {
    m_updateCycle = maxCycle;
  }
  symbolsUntilUpdate = m_updateCycle;
}

void ArithmeticBitModel::reset() noexcept {
  bit0Count = 1;
  m_bitCount = 2;
  bit0Probability = 1U << (kBitLengthShift - 1);
  m_updateCycle = bitsUntilUpdate = 4;
}

void ArithmeticBitModel::update() noexcept {
  if ((m_bitCount += m_updateCycle) > kBitMaxCount) {
    m_bitCount = (m_bitCount + 1) >> 1;
    bit0Count = (bit0Count + 1) >> 1;
    if (bit0Count == m_bitCount) {
      ++m_bitCount;
    }
  }
  const std::uint32_t scale = 0x80000000U / m_bitCount;
  bit0Probability = (bit0Count * scale) >> (31 - kBitLengthShift);
  m_updateCycle = (5 * m_updateCycle) >> 2;
  if (m_updateCycle > 64) {
    m_updateCycle = 64;
  }
  bitsUntilUpdate = m_updateCycle;
}

}  // namespace lidarscope::core::io::laz
