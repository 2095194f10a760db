#include "core/io/laz/IntegerCoder.h"

namespace lidarscope::core::io::laz {

IntegerCoder::IntegerCoder(unsigned bits, unsigned contexts, bool withDecoderTables,
                           unsigned bitsHigh)
    : m_bitsHigh(bitsHigh) {
  unsigned correctorBits = 32;
  if (bits > 0 && bits < 32) {
    correctorBits = bits;
    m_correctorRange = std::int64_t{1} << bits;
    m_correctorMin = static_cast<std::int32_t>(-(m_correctorRange / 2));
    m_correctorMax = static_cast<std::int32_t>(m_correctorMin + m_correctorRange - 1);
    m_valueMask = static_cast<std::uint32_t>(m_correctorRange - 1);
  } else {
    m_correctorRange = 0;
    m_correctorMin = INT32_MIN;
    m_correctorMax = INT32_MAX;
    m_valueMask = 0xFFFFFFFFU;
  }
  m_kModels.reserve(contexts);
  for (unsigned c = 0; c < contexts; ++c) {
    m_kModels.emplace_back(correctorBits + 1, withDecoderTables);
  }
  m_correctorModels.reserve(correctorBits);
  for (unsigned k = 1; k <= correctorBits; ++k) {
    m_correctorModels.emplace_back(1U << (k <= bitsHigh ? k : bitsHigh), withDecoderTables);
  }
}

void IntegerCoder::reset() {
  for (auto& model : m_kModels) {
    model.reset();
  }
  for (auto& model : m_correctorModels) {
    model.reset();
  }
  m_zeroModel.reset();
  m_k = 0;
}

}  // namespace lidarscope::core::io::laz
