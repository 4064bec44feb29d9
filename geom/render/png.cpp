// encode_png with a PngCache: the bytes of stb_image_write's PNG writer (stbi_write_png_to_mem
// at its defaults: compression level 8, the filter chosen per row, no flip), made again only where
// the image changed. stb's writer is followed step by step: its row filters, its DEFLATE (one
// block of fixed Huffman codes, a hash table of 16384 chains of at most 16 positions, lazy
// matching), its fallback to stored blocks, its Adler-32 and CRC-32. tests/test_render_cache.cpp
// compares the two over random images and random edits.
//
// What makes a replay cheap:
// - a row's filtered bytes depend on the row and the one above: rows whose two are unchanged
//   keep the last image's;
// - the compressor's state at a position is its output so far (bits), and per hash chain the
//   number of positions it holds and those within the 32 KiB window (older ones are never matched
//   again; they only count for when a chain is halved). Kept every 64 KiB of input, a state lets
//   the compressor start again just before the first changed byte; and at a later kept position
//   where the new run's state equals the last run's, with the data from 32 KiB before on equal,
//   everything after is the last run's output, which is copied.

#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <vector>

#include <fmt/format.h>

#include "geom/mesh/errors.h"
#include "geom/render/render.h"

namespace fishbone::geom {

namespace {

constexpr int hash_size = 16384;  // stbiw__ZHASH
constexpr int quality = 8;        // stbi_write_png_compression_level
constexpr int chain_limit = 2 * quality;
constexpr int window = 32768;
constexpr int checkpoint_interval = 65536;
constexpr int out_of_window = -(1 << 30);  // a stand-in for a position no longer in the window

// stbiw__zhash
unsigned hash3(const std::uint8_t* data) {
  std::uint32_t hash = data[0] + (data[1] << 8) + (data[2] << 16);
  hash ^= hash << 3;
  hash += hash >> 5;
  hash ^= hash << 4;
  hash += hash >> 17;
  hash ^= hash << 25;
  hash += hash >> 6;
  return hash & (hash_size - 1);
}

// stbiw__zlib_countm
int common_length(const std::uint8_t* a, const std::uint8_t* b, int limit) {
  int i = 0;
  for (; i < limit && i < 258; ++i)
    if (a[i] != b[i]) break;
  return i;
}

// stbiw__zlib_bitrev
int bit_reverse(int code, int bits) {
  int result = 0;
  while (bits--) {
    result = (result << 1) | (code & 1);
    code >>= 1;
  }
  return result;
}

// The compressor's state at a token boundary, without the positions that left the window.
struct Checkpoint {
  int position = 0;
  unsigned bits = 0;
  int bit_count = 0;
  std::size_t out_size = 0;
  std::vector<std::uint8_t> counts;  // per chain: positions held
  std::vector<std::uint8_t> kept;    // per chain: of them, within the window
  std::vector<int> positions;        // those, chain by chain
  bool same_state(const Checkpoint& other) const {
    return position == other.position && bits == other.bits && bit_count == other.bit_count &&
           counts == other.counts && kept == other.kept && positions == other.positions;
  }
};

class Deflater {
 public:
  Deflater(const std::uint8_t* data, int length) : data_(data), length_(length) {
    chains_.assign(static_cast<std::size_t>(hash_size) * chain_limit, 0);
    counts_.assign(hash_size, 0);
  }

  void start() {
    out_ = {0x78, 0x5e};  // DEFLATE 32K window, FLEVEL = 1
    add(1, 1);            // BFINAL = 1
    add(1, 2);            // BTYPE = 1: fixed Huffman codes
    position_ = 0;
  }

  void resume(const Checkpoint& checkpoint, const std::vector<std::uint8_t>& out) {
    out_.assign(out.begin(), out.begin() + static_cast<std::ptrdiff_t>(checkpoint.out_size));
    bits_ = checkpoint.bits;
    bit_count_ = checkpoint.bit_count;
    position_ = checkpoint.position;
    std::size_t next = 0;
    for (int h = 0; h < hash_size; ++h) {
      const int count = checkpoint.counts[static_cast<std::size_t>(h)];
      const int kept = checkpoint.kept[static_cast<std::size_t>(h)];
      int* chain = &chains_[static_cast<std::size_t>(h) * chain_limit];
      for (int k = 0; k < count - kept; ++k) chain[k] = out_of_window;
      for (int k = count - kept; k < count; ++k) chain[k] = checkpoint.positions[next++];
      counts_[static_cast<std::size_t>(h)] = static_cast<std::uint8_t>(count);
    }
  }

  Checkpoint checkpoint() const {
    Checkpoint c;
    c.position = position_;
    c.bits = bits_;
    c.bit_count = bit_count_;
    c.out_size = out_.size();
    c.counts = counts_;
    c.kept.assign(hash_size, 0);
    for (int h = 0; h < hash_size; ++h) {
      const int* chain = &chains_[static_cast<std::size_t>(h) * chain_limit];
      const int count = counts_[static_cast<std::size_t>(h)];
      int first = 0;
      while (first < count && !(chain[first] > position_ - window)) ++first;
      c.kept[static_cast<std::size_t>(h)] = static_cast<std::uint8_t>(count - first);
      c.positions.insert(c.positions.end(), chain + first, chain + count);
    }
    return c;
  }

  int position() const { return position_; }
  bool done() const { return !(position_ < length_ - 3); }

  // stbi_zlib_compress's loop body: one literal or one match.
  void step() {
    static constexpr unsigned short length_base[] = {3,  4,  5,  6,   7,   8,   9,   10,  11,  13,
                                                     15, 17, 19, 23,  27,  31,  35,  43,  51,  59,
                                                     67, 83, 99, 115, 131, 163, 195, 227, 258, 259};
    static constexpr unsigned char length_extra[] = {0, 0, 0, 0, 0, 0, 0, 0, 1, 1, 1, 1, 2, 2, 2,
                                                     2, 3, 3, 3, 3, 4, 4, 4, 4, 5, 5, 5, 5, 0};
    static constexpr unsigned short distance_base[] = {
        1,    2,    3,    4,    5,    7,     9,     13,    17,   25,   33,
        49,   65,   97,   129,  193,  257,   385,   513,   769,  1025, 1537,
        2049, 3073, 4097, 6145, 8193, 12289, 16385, 24577, 32768};
    static constexpr unsigned char distance_extra[] = {0, 0, 0,  0,  1,  1,  2,  2,  3,  3,
                                                       4, 4, 5,  5,  6,  6,  7,  7,  8,  8,
                                                       9, 9, 10, 10, 11, 11, 12, 12, 13, 13};
    const int i = position_;
    unsigned h = hash3(data_ + i);
    int best = 3;
    int best_at = -1;
    {
      const int* chain = &chains_[static_cast<std::size_t>(h) * chain_limit];
      const int n = counts_[h];
      for (int j = 0; j < n; ++j)
        if (chain[j] > i - window) {
          const int d = common_length(data_ + chain[j], data_ + i, length_ - i);
          if (d >= best) {
            best = d;
            best_at = chain[j];
          }
        }
    }
    {  // a full chain loses its older half, then the position is added
      int* chain = &chains_[static_cast<std::size_t>(h) * chain_limit];
      if (counts_[h] == chain_limit) {
        std::memmove(chain, chain + quality, sizeof(int) * quality);
        counts_[h] = quality;
      }
      chain[counts_[h]++] = i;
    }
    if (best_at >= 0) {  // lazy matching: a longer match at the next byte makes this a literal
      h = hash3(data_ + i + 1);
      const int* chain = &chains_[static_cast<std::size_t>(h) * chain_limit];
      const int n = counts_[h];
      for (int j = 0; j < n; ++j)
        if (chain[j] > i - (window - 1)) {
          const int e = common_length(data_ + chain[j], data_ + i + 1, length_ - i - 1);
          if (e > best) {
            best_at = -1;
            break;
          }
        }
    }
    if (best_at >= 0) {
      const int d = i - best_at;
      int j = 0;
      while (best > length_base[j + 1] - 1) ++j;
      huff(j + 257);
      if (length_extra[j]) add(static_cast<unsigned>(best - length_base[j]), length_extra[j]);
      j = 0;
      while (d > distance_base[j + 1] - 1) ++j;
      add(static_cast<unsigned>(bit_reverse(j, 5)), 5);
      if (distance_extra[j]) add(static_cast<unsigned>(d - distance_base[j]), distance_extra[j]);
      position_ += best;
    } else {
      huff_literal(data_[i]);
      ++position_;
    }
  }

  // The last bytes as literals, the end of the block, the padding to a byte.
  void finish() {
    for (; position_ < length_; ++position_) huff_literal(data_[position_]);
    huff(256);
    while (bit_count_) add(0, 1);
  }

  std::vector<std::uint8_t>& out() { return out_; }

 private:
  void add(unsigned code, int bits) {
    bits_ |= code << bit_count_;
    bit_count_ += bits;
    while (bit_count_ >= 8) {
      out_.push_back(static_cast<std::uint8_t>(bits_));
      bits_ >>= 8;
      bit_count_ -= 8;
    }
  }
  void huffa(int b, int c) { add(static_cast<unsigned>(bit_reverse(b, c)), c); }
  void huff(int n) {
    if (n <= 143)
      huffa(0x30 + n, 8);
    else if (n <= 255)
      huffa(0x190 + n - 144, 9);
    else if (n <= 279)
      huffa(n - 256, 7);
    else
      huffa(0xc0 + n - 280, 8);
  }
  void huff_literal(int n) {
    if (n <= 143)
      huffa(0x30 + n, 8);
    else
      huffa(0x190 + n - 144, 9);
  }

  const std::uint8_t* data_;
  int length_;
  std::vector<int> chains_;           // hash_size chains of chain_limit positions
  std::vector<std::uint8_t> counts_;  // per chain
  std::vector<std::uint8_t> out_;
  unsigned bits_ = 0;
  int bit_count_ = 0;
  int position_ = 0;
};

std::uint8_t paeth(int a, int b, int c) {
  const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
  if (pa <= pb && pa <= pc) return static_cast<std::uint8_t>(a);
  if (pb <= pc) return static_cast<std::uint8_t>(b);
  return static_cast<std::uint8_t>(c);
}

// stbiw__encode_png_line: row y with filter 0..4 (on the first row, 3 and 4 without the row
// above).
void filter_row(const std::uint8_t* pixels, int stride, int y, int filter, std::uint8_t* line) {
  static constexpr int mapping[] = {0, 1, 2, 3, 4};
  static constexpr int first_mapping[] = {0, 1, 0, 5, 6};
  const int type = (y != 0 ? mapping : first_mapping)[filter];
  const std::uint8_t* z = pixels + static_cast<std::ptrdiff_t>(stride) * y;
  constexpr int n = 3;
  if (type == 0) {
    std::memcpy(line, z, static_cast<std::size_t>(stride));
    return;
  }
  const auto put = [&](int i, int value) { line[i] = static_cast<std::uint8_t>(value); };
  for (int i = 0; i < n; ++i) switch (type) {
      case 1:
        put(i, z[i]);
        break;
      case 2:
        put(i, z[i] - z[i - stride]);
        break;
      case 3:
        put(i, z[i] - (z[i - stride] >> 1));
        break;
      case 4:
        put(i, z[i] - paeth(0, z[i - stride], 0));
        break;
      default:
        put(i, z[i]);
        break;  // 5, 6
    }
  switch (type) {
    case 1:
      for (int i = n; i < stride; ++i) put(i, z[i] - z[i - n]);
      break;
    case 2:
      for (int i = n; i < stride; ++i) put(i, z[i] - z[i - stride]);
      break;
    case 3:
      for (int i = n; i < stride; ++i) put(i, z[i] - ((z[i - n] + z[i - stride]) >> 1));
      break;
    case 4:
      for (int i = n; i < stride; ++i)
        put(i, z[i] - paeth(z[i - n], z[i - stride], z[i - stride - n]));
      break;
    case 5:
      for (int i = n; i < stride; ++i) put(i, z[i] - (z[i - n] >> 1));
      break;
    default:
      for (int i = n; i < stride; ++i) put(i, z[i] - paeth(z[i - n], 0, 0));
      break;
  }
}

// Row y's filter byte and filtered bytes into `out` (stride + 1 bytes): the filter whose bytes,
// as signed values, have the smallest sum of magnitudes, the first of equal sums.
void encode_row(const std::uint8_t* pixels, int stride, int y, std::uint8_t* out,
                std::vector<std::uint8_t>& line) {
  int best_filter = 0, best_value = 0x7fffffff;
  for (int filter = 0; filter < 5; ++filter) {
    filter_row(pixels, stride, y, filter, line.data());
    int estimate = 0;
    for (int i = 0; i < stride; ++i) estimate += std::abs(static_cast<std::int8_t>(line[i]));
    if (estimate < best_value) {
      best_value = estimate;
      best_filter = filter;
    }
  }
  if (best_filter != 4) filter_row(pixels, stride, y, best_filter, line.data());
  out[0] = static_cast<std::uint8_t>(best_filter);
  std::memcpy(out + 1, line.data(), static_cast<std::size_t>(stride));
}

std::uint32_t crc32(const std::uint8_t* data, std::size_t length) {
  static const std::array<std::uint32_t, 256> table = [] {
    std::array<std::uint32_t, 256> t{};
    for (std::uint32_t n = 0; n < 256; ++n) {
      std::uint32_t c = n;
      for (int k = 0; k < 8; ++k) c = (c & 1) ? 0xEDB88320u ^ (c >> 1) : c >> 1;
      t[n] = c;
    }
    return t;
  }();
  std::uint32_t crc = ~0u;
  for (std::size_t i = 0; i < length; ++i) crc = (crc >> 8) ^ table[(data[i] ^ crc) & 0xff];
  return ~crc;
}

void put32(std::vector<std::uint8_t>& out, std::uint32_t v) {
  out.push_back(static_cast<std::uint8_t>(v >> 24));
  out.push_back(static_cast<std::uint8_t>(v >> 16));
  out.push_back(static_cast<std::uint8_t>(v >> 8));
  out.push_back(static_cast<std::uint8_t>(v));
}

// A chunk: length, tag, data, CRC of tag and data.
void put_chunk(std::vector<std::uint8_t>& out, const char* tag, const std::uint8_t* data,
               std::size_t length) {
  put32(out, static_cast<std::uint32_t>(length));
  const std::size_t start = out.size();
  out.insert(out.end(), tag, tag + 4);
  if (length > 0) out.insert(out.end(), data, data + length);
  put32(out, crc32(out.data() + start, length + 4));
}

}  // namespace

struct PngCache::State {
  bool valid = false;  // the fields below are those of the last image
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgb;        // the image
  std::vector<std::uint8_t> filtered;   // filter byte and filtered row, row by row
  std::vector<std::uint8_t> deflate;    // the compressed stream before the Adler-32
  std::vector<Checkpoint> checkpoints;  // checkpoint k: at the first token boundary >= k * 64 KiB
};

PngCache::PngCache() = default;
PngCache::~PngCache() = default;
PngCache::PngCache(PngCache&&) noexcept = default;
PngCache& PngCache::operator=(PngCache&&) noexcept = default;

std::vector<std::uint8_t> encode_png(const Image& image, PngCache& cache) {
  if (image.width < 1 || image.height < 1 ||
      image.rgb.size() !=
          static_cast<std::size_t>(image.width) * static_cast<std::size_t>(image.height) * 3)
    return encode_png(image);  // its error
  if (!cache.state_) cache.state_ = std::make_unique<PngCache::State>();
  PngCache::State& state = *cache.state_;
  const int stride = image.width * 3;
  const std::size_t row_bytes = static_cast<std::size_t>(stride) + 1;
  const std::size_t length = row_bytes * static_cast<std::size_t>(image.height);
  if (length > static_cast<std::size_t>(1 << 30)) return encode_png(image);  // stb's own limits
  const bool reuse = state.valid && state.width == image.width && state.height == image.height;
  state.valid = false;  // until this image is whole
  cache.stats_ = {reuse, 0, 0, length};

  // The rows to filter again: those that changed and those below them.
  std::vector<std::uint8_t> line(static_cast<std::size_t>(stride)), before(row_bytes);
  state.filtered.resize(length);
  std::size_t first_change = length, last_change = 0;  // of the filtered bytes
  bool changed_above = false;
  for (int y = 0; y < image.height; ++y) {
    const std::size_t at = static_cast<std::size_t>(y) * static_cast<std::size_t>(stride);
    const bool changed = !reuse || std::memcmp(image.rgb.data() + at, state.rgb.data() + at,
                                               static_cast<std::size_t>(stride)) != 0;
    if (changed || changed_above) {
      std::uint8_t* row = state.filtered.data() + static_cast<std::size_t>(y) * row_bytes;
      if (reuse) std::memcpy(before.data(), row, row_bytes);
      encode_row(image.rgb.data(), stride, y, row, line);
      ++cache.stats_.rows_filtered;
      if (!reuse || std::memcmp(before.data(), row, row_bytes) != 0) {
        first_change = std::min(first_change, static_cast<std::size_t>(y) * row_bytes);
        last_change = static_cast<std::size_t>(y + 1) * row_bytes - 1;
      }
    }
    changed_above = changed;
  }
  state.rgb = image.rgb;
  state.width = image.width;
  state.height = image.height;

  // Compressed from the last checkpoint well before the first change (its state depends on the
  // bytes up to 259 past it: the matches that end there compared them), up to a checkpoint where
  // the new state is the old one with 32 KiB of unchanged data behind it.
  const int data_length = static_cast<int>(length);
  Deflater deflater(state.filtered.data(), data_length);
  std::vector<Checkpoint> checkpoints;
  std::size_t next = 0;                   // the next checkpoint's index
  if (reuse && first_change == length) {  // the same data: the same stream
    checkpoints = std::move(state.checkpoints);
    deflater.out() = std::move(state.deflate);
  } else {
    if (reuse) {
      std::size_t from = 0;  // how many checkpoints are kept
      while (from < state.checkpoints.size() &&
             static_cast<std::size_t>(state.checkpoints[from].position) + 300 <= first_change)
        ++from;
      if (from > 0) {
        deflater.resume(state.checkpoints[from - 1], state.deflate);
        checkpoints.assign(
            std::make_move_iterator(state.checkpoints.begin()),
            std::make_move_iterator(state.checkpoints.begin() + static_cast<std::ptrdiff_t>(from)));
        next = from;
      } else {
        deflater.start();
      }
    } else {
      deflater.start();
    }
    bool copied = false;
    const std::size_t compressed_from = static_cast<std::size_t>(deflater.position());
    while (!deflater.done()) {
      if (static_cast<std::size_t>(deflater.position()) >= next * checkpoint_interval) {
        checkpoints.push_back(deflater.checkpoint());
        const Checkpoint& now = checkpoints.back();
        if (reuse && next < state.checkpoints.size() &&
            static_cast<std::size_t>(now.position) > last_change + window &&
            now.same_state(state.checkpoints[next])) {
          // From here on the last run's output, and its checkpoints shifted.
          const Checkpoint& old = state.checkpoints[next];
          std::vector<std::uint8_t>& out = deflater.out();
          out.insert(out.end(), state.deflate.begin() + static_cast<std::ptrdiff_t>(old.out_size),
                     state.deflate.end());
          const std::ptrdiff_t shift =
              static_cast<std::ptrdiff_t>(now.out_size) - static_cast<std::ptrdiff_t>(old.out_size);
          for (std::size_t k = next + 1; k < state.checkpoints.size(); ++k) {
            checkpoints.push_back(std::move(state.checkpoints[k]));
            checkpoints.back().out_size = static_cast<std::size_t>(
                static_cast<std::ptrdiff_t>(checkpoints.back().out_size) + shift);
          }
          cache.stats_.bytes_compressed = static_cast<std::size_t>(now.position) - compressed_from;
          copied = true;
          break;
        }
        ++next;
      }
      deflater.step();
    }
    if (!copied) {
      cache.stats_.bytes_compressed = length - compressed_from;
      deflater.finish();
    }
  }
  state.deflate = std::move(deflater.out());
  state.checkpoints = std::move(checkpoints);

  std::vector<std::uint8_t> zlib;
  const std::vector<std::uint8_t>& data = state.filtered;
  if (state.deflate.size() > length + 2 + ((length + 32766) / 32767) * 5) {
    // Stored blocks instead, when compressing made it larger (stb's rule).
    zlib.assign(state.deflate.begin(), state.deflate.begin() + 2);
    for (std::size_t j = 0; j < length;) {
      const std::size_t block = std::min<std::size_t>(length - j, 32767);
      zlib.push_back(length - j == block ? 1 : 0);
      zlib.push_back(static_cast<std::uint8_t>(block));
      zlib.push_back(static_cast<std::uint8_t>(block >> 8));
      zlib.push_back(static_cast<std::uint8_t>(~block));
      zlib.push_back(static_cast<std::uint8_t>(~block >> 8));
      zlib.insert(zlib.end(), data.begin() + static_cast<std::ptrdiff_t>(j),
                  data.begin() + static_cast<std::ptrdiff_t>(j + block));
      j += block;
    }
  } else {
    zlib = state.deflate;
  }
  {  // Adler-32 of the filtered data, in stb's blocks
    std::uint32_t s1 = 1, s2 = 0;
    std::size_t block = length % 5552;
    for (std::size_t j = 0; j < length;) {
      for (std::size_t i = 0; i < block; ++i) {
        s1 += data[j + i];
        s2 += s1;
      }
      s1 %= 65521;
      s2 %= 65521;
      j += block;
      block = 5552;
    }
    put32(zlib, (s2 << 16) | s1);
  }

  std::vector<std::uint8_t> png{137, 80, 78, 71, 13, 10, 26, 10};
  png.reserve(8 + 25 + 12 + zlib.size() + 12);
  std::vector<std::uint8_t> header;
  put32(header, static_cast<std::uint32_t>(image.width));
  put32(header, static_cast<std::uint32_t>(image.height));
  header.insert(header.end(), {8, 2, 0, 0, 0});  // 8 bits, RGB, deflate, adaptive, no interlace
  put_chunk(png, "IHDR", header.data(), header.size());
  put_chunk(png, "IDAT", zlib.data(), zlib.size());
  put_chunk(png, "IEND", nullptr, 0);
  state.valid = true;
  return png;
}

}  // namespace fishbone::geom
