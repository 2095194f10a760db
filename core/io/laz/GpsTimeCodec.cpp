#include "core/io/laz/GpsTimeCodec.h"

#include "core/io/laz/ArithmeticDecoder.h"
#include "core/io/laz/ArithmeticEncoder.h"

namespace lidarscope::core::io::laz {

namespace {

// Symbols in version 3 numbering (version 2 adds one from kCodeFull on, and to every zero-diff
// symbol).
constexpr int kMulti = 500;          // largest multiplier coded as itself
constexpr int kMultiMinus = -10;     // smallest negative multiplier
constexpr unsigned kCodeFull = 511;  // a full 64-bit time; kCodeFull + i: switch to sequence +i

bool fits32(std::int64_t v) noexcept { return v == static_cast<std::int32_t>(v); }
std::int32_t high32(std::int64_t v) noexcept {
  return static_cast<std::int32_t>(static_cast<std::uint64_t>(v) >> 32);
}
std::int32_t wrapMul(int a, std::int32_t b) noexcept {
  return static_cast<std::int32_t>(static_cast<std::uint32_t>(a) * static_cast<std::uint32_t>(b));
}
std::int64_t wrapSub(std::int64_t a, std::int64_t b) noexcept {
  return static_cast<std::int64_t>(static_cast<std::uint64_t>(a) - static_cast<std::uint64_t>(b));
}
std::int64_t wrapAdd(std::int64_t a, std::int32_t b) noexcept {
  return static_cast<std::int64_t>(static_cast<std::uint64_t>(a) +
                                   static_cast<std::uint64_t>(std::int64_t{b}));
}

}  // namespace

GpsTimeCodec::GpsTimeCodec(bool hasUnchangedSymbol, bool withDecoderTables)
    : m_unchanged(hasUnchangedSymbol ? 1U : 0U),
      m_multi(515 + m_unchanged, withDecoderTables),
      m_zeroDiff(5 + m_unchanged, withDecoderTables),
      m_diff(32, 9, withDecoderTables) {}

void GpsTimeCodec::start(std::uint64_t timeBits) {
  m_multi.reset();
  m_zeroDiff.reset();
  m_diff.reset();
  m_last = m_next = 0;
  for (int s = 0; s < 4; ++s) {
    m_time[s] = 0;
    m_lastDiff[s] = 0;
    m_extremeCount[s] = 0;
  }
  m_time[0] = static_cast<std::int64_t>(timeBits);
}

void GpsTimeCodec::countExtreme(std::int32_t diff) noexcept {
  // After four differences far from the expected multiple, expect this one instead.
  if (++m_extremeCount[m_last] > 3) {
    m_lastDiff[m_last] = diff;
    m_extremeCount[m_last] = 0;
  }
}

template <class Coder>
std::uint64_t GpsTimeCodec::code(Coder& coder, std::uint64_t timeBits) {
  if constexpr (Coder::kEncoding) {
    encode(coder, static_cast<std::int64_t>(timeBits));
  } else {
    decode(coder);
  }
  return last();
}

template <class Coder>
void GpsTimeCodec::encode(Coder& coder, std::int64_t time) {
  for (;;) {
    const std::int64_t diff64 = wrapSub(time, m_time[m_last]);
    if (m_lastDiff[m_last] == 0) {
      if (m_unchanged != 0 && diff64 == 0) {
        coder.symbol(m_zeroDiff, 0);
        return;
      }
      if (fits32(diff64)) {
        const auto diff = static_cast<std::int32_t>(diff64);
        coder.symbol(m_zeroDiff, shifted(0));
        m_diff.code(coder, 0, diff, 0);
        m_lastDiff[m_last] = diff;
        m_extremeCount[m_last] = 0;
        m_time[m_last] = time;
        return;
      }
    } else {
      if (m_unchanged != 0 && diff64 == 0) {
        coder.symbol(m_multi, kCodeFull);  // version 2's unchanged symbol
        return;
      }
      if (fits32(diff64)) {
        const auto diff = static_cast<std::int32_t>(diff64);
        const std::int32_t last = m_lastDiff[m_last];
        // The multiplier rounded as the format does, in single precision; clamped before the
        // conversion so that huge ratios cannot overflow it.
        const float ratio = static_cast<float>(diff) / static_cast<float>(last);
        int multi = ratio >= static_cast<float>(kMulti)        ? kMulti
                    : ratio <= static_cast<float>(kMultiMinus) ? kMultiMinus
                    : ratio >= 0.0F                            ? static_cast<int>(ratio + 0.5F)
                                                               : static_cast<int>(ratio - 0.5F);
        if (multi == 1) {
          coder.symbol(m_multi, 1);
          m_diff.code(coder, last, diff, 1);
          m_extremeCount[m_last] = 0;
        } else if (multi > 0 && multi < kMulti) {
          coder.symbol(m_multi, static_cast<unsigned>(multi));
          m_diff.code(coder, wrapMul(multi, last), diff, multi < 10 ? 2 : 3);
        } else if (multi >= kMulti) {
          coder.symbol(m_multi, kMulti);
          m_diff.code(coder, wrapMul(kMulti, last), diff, 4);
          countExtreme(diff);
        } else if (multi < 0 && multi > kMultiMinus) {
          coder.symbol(m_multi, static_cast<unsigned>(kMulti - multi));
          m_diff.code(coder, wrapMul(multi, last), diff, 5);
        } else if (multi < 0) {
          coder.symbol(m_multi, static_cast<unsigned>(kMulti - kMultiMinus));
          m_diff.code(coder, wrapMul(kMultiMinus, last), diff, 6);
          countExtreme(diff);
        } else {
          coder.symbol(m_multi, 0);
          m_diff.code(coder, 0, diff, 7);
          countExtreme(diff);
        }
        m_time[m_last] = time;
        return;
      }
    }
    // Too far for 32 bits: another sequence within reach, or a new one with the full value.
    bool switched = false;
    for (unsigned i = 1; i < 4 && !switched; ++i) {
      if (fits32(wrapSub(time, m_time[(m_last + i) & 3U]))) {
        if (m_lastDiff[m_last] == 0) {
          coder.symbol(m_zeroDiff, shifted(i + 1));
        } else {
          coder.symbol(m_multi, shifted(kCodeFull + i));
        }
        m_last = (m_last + i) & 3U;
        switched = true;
      }
    }
    if (switched) {
      continue;
    }
    if (m_lastDiff[m_last] == 0) {
      coder.symbol(m_zeroDiff, shifted(1));
    } else {
      coder.symbol(m_multi, shifted(kCodeFull));
    }
    m_diff.code(coder, high32(m_time[m_last]), high32(time), 8);
    coder.int32(static_cast<std::uint32_t>(static_cast<std::uint64_t>(time)));
    m_next = (m_next + 1) & 3U;
    m_last = m_next;
    m_lastDiff[m_last] = 0;
    m_extremeCount[m_last] = 0;
    m_time[m_last] = time;
    return;
  }
}

template <class Coder>
void GpsTimeCodec::decode(Coder& coder) {
  const auto readFull = [&] {
    m_next = (m_next + 1) & 3U;
    const auto high = static_cast<std::uint32_t>(m_diff.code(coder, high32(m_time[m_last]), 0, 8));
    const std::uint32_t low = coder.int32();
    m_time[m_next] = static_cast<std::int64_t>((std::uint64_t{high} << 32) | low);
    m_last = m_next;
    m_lastDiff[m_last] = 0;
    m_extremeCount[m_last] = 0;
  };
  for (;;) {
    if (m_lastDiff[m_last] == 0) {
      unsigned s = coder.symbol(m_zeroDiff);
      if (m_unchanged != 0 && s == 0) {
        return;
      }
      s -= m_unchanged;
      if (s == 0) {
        const std::int32_t diff = m_diff.code(coder, 0, 0, 0);
        m_lastDiff[m_last] = diff;
        m_time[m_last] = wrapAdd(m_time[m_last], diff);
        m_extremeCount[m_last] = 0;
      } else if (s == 1) {
        readFull();
      } else {
        m_last = (m_last + s - 1) & 3U;
        continue;
      }
      return;
    }
    const unsigned s = coder.symbol(m_multi);
    const std::int32_t last = m_lastDiff[m_last];
    if (s == 1) {
      m_time[m_last] = wrapAdd(m_time[m_last], m_diff.code(coder, last, 0, 1));
      m_extremeCount[m_last] = 0;
      return;
    }
    if (s < kCodeFull) {
      std::int32_t diff;
      if (s == 0) {
        diff = m_diff.code(coder, 0, 0, 7);
        countExtreme(diff);
      } else if (s < static_cast<unsigned>(kMulti)) {
        diff = m_diff.code(coder, wrapMul(static_cast<int>(s), last), 0, s < 10 ? 2 : 3);
      } else if (s == static_cast<unsigned>(kMulti)) {
        diff = m_diff.code(coder, wrapMul(kMulti, last), 0, 4);
        countExtreme(diff);
      } else {
        const int multi = kMulti - static_cast<int>(s);
        if (multi > kMultiMinus) {
          diff = m_diff.code(coder, wrapMul(multi, last), 0, 5);
        } else {
          diff = m_diff.code(coder, wrapMul(kMultiMinus, last), 0, 6);
          countExtreme(diff);
        }
      }
      m_time[m_last] = wrapAdd(m_time[m_last], diff);
      return;
    }
    if (m_unchanged != 0 && s == kCodeFull) {
      return;
    }
    const unsigned v3 = s - m_unchanged;
    if (v3 == kCodeFull) {
      readFull();
      return;
    }
    m_last = (m_last + v3 - kCodeFull) & 3U;
  }
}

template std::uint64_t GpsTimeCodec::code(ArithmeticDecoder&, std::uint64_t);
template std::uint64_t GpsTimeCodec::code(ArithmeticEncoder&, std::uint64_t);

}  // namespace lidarscope::core::io::laz
