#include "sweep/completion_log.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>
#include <fstream>
#include <stdexcept>

#include "sweep/hashing.hpp"

namespace storesep::sweep {
namespace {

constexpr char kMagic[8] = {'S', 'S', 'E', 'P', 'L', 'O', 'G', '2'};
constexpr std::size_t kHeaderBytes = 8 + 8 + 8 + 8;  // magic, spec hash, run count, header hash
constexpr std::uint64_t kRecordMagic = 0x52554e5245434f52ull;  // "RUNRECOR"
constexpr std::size_t kRecordOverhead = 8 * 4;                  // magic, run id, size, hash
constexpr std::uint64_t kMaxPayload = std::uint64_t{1} << 34;

double NowSeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

class Encoder {
 public:
  explicit Encoder(std::vector<unsigned char>& out) : out_(out) {}
  template <class T>
  void Put(const T& value) {
    const auto* p = reinterpret_cast<const unsigned char*>(&value);
    out_.insert(out_.end(), p, p + sizeof(T));
  }
  void PutString(const std::string& text) {
    Put<std::uint64_t>(text.size());
    out_.insert(out_.end(), text.begin(), text.end());
  }
  void PutDoubles(const std::vector<double>& values) {
    Put<std::uint64_t>(values.size());
    const auto* p = reinterpret_cast<const unsigned char*>(values.data());
    out_.insert(out_.end(), p, p + values.size() * sizeof(double));
  }

 private:
  std::vector<unsigned char>& out_;
};

class Decoder {
 public:
  Decoder(const unsigned char* data, std::size_t size) : data_(data), size_(size) {}
  template <class T>
  T Get() {
    T value;
    Need(sizeof(T));
    std::memcpy(&value, data_ + at_, sizeof(T));
    at_ += sizeof(T);
    return value;
  }
  std::string GetString() {
    const auto n = Get<std::uint64_t>();
    Need(n);
    std::string text(reinterpret_cast<const char*>(data_ + at_), n);
    at_ += n;
    return text;
  }
  std::vector<double> GetDoubles() {
    const auto n = Get<std::uint64_t>();
    Need(n * sizeof(double));
    std::vector<double> values(n);
    std::memcpy(values.data(), data_ + at_, n * sizeof(double));
    at_ += n * sizeof(double);
    return values;
  }

 private:
  void Need(std::uint64_t n) const {
    if (n > size_ - at_) throw std::runtime_error("completion log record is truncated");
  }
  const unsigned char* data_;
  std::size_t size_;
  std::size_t at_ = 0;
};

void EncodeResult(const trajectory::TrajectoryResult& r, std::vector<unsigned char>& out) {
  Encoder e(out);
  e.Put<std::int32_t>(static_cast<std::int32_t>(r.status));
  e.PutString(r.message);
  e.Put(r.t_end_s);
  e.Put<std::int32_t>(r.derivative_evaluations);
  e.Put<std::int32_t>(r.accepted_steps);
  e.Put<std::uint8_t>(r.end_of_stroke.reached ? 1 : 0);
  e.Put(r.end_of_stroke.t_s);
  e.Put(r.end_of_stroke.w_mps);
  e.Put(r.end_of_stroke.q_radps);
  e.Put(r.maxima.max_abs_dtheta_rad);
  e.Put(r.maxima.max_abs_dpsi_rad);
  e.Put(r.maxima.max_abs_dphi_rad);
  e.Put(r.maxima.max_abs_q_radps);
  e.Put(r.maxima.max_abs_r_radps);
  // The clearance summary as the results file stores it (per-component details stay out).
  const trajectory::ClearanceSummary& c = r.clearance;
  e.Put<std::uint8_t>(c.evaluated ? 1 : 0);
  e.Put(c.min_distance_m);
  e.Put(c.t_min_s);
  e.PutString(c.nearest_component);
  e.Put<std::uint8_t>(c.collision ? 1 : 0);
  e.PutString(c.collision_component);
  e.Put(c.collision_t_s);
  e.Put<std::uint8_t>(c.verdict.safe ? 1 : 0);
  e.PutString(c.verdict.first_failed);
  e.PutDoubles(r.history.t_s);
  e.Put<std::uint64_t>(r.history.channels.size());
  for (const auto& channel : r.history.channels) {
    e.PutString(channel.name);
    e.PutString(channel.unit);
    e.PutDoubles(channel.values);
  }
}

trajectory::TrajectoryResult DecodeResult(const unsigned char* data, std::size_t size) {
  Decoder d(data, size);
  trajectory::TrajectoryResult r;
  r.status = static_cast<trajectory::TrajectoryStatus>(d.Get<std::int32_t>());
  r.message = d.GetString();
  r.t_end_s = d.Get<double>();
  r.derivative_evaluations = d.Get<std::int32_t>();
  r.accepted_steps = d.Get<std::int32_t>();
  r.end_of_stroke.reached = d.Get<std::uint8_t>() != 0;
  r.end_of_stroke.t_s = d.Get<double>();
  r.end_of_stroke.w_mps = d.Get<double>();
  r.end_of_stroke.q_radps = d.Get<double>();
  r.maxima.max_abs_dtheta_rad = d.Get<double>();
  r.maxima.max_abs_dpsi_rad = d.Get<double>();
  r.maxima.max_abs_dphi_rad = d.Get<double>();
  r.maxima.max_abs_q_radps = d.Get<double>();
  r.maxima.max_abs_r_radps = d.Get<double>();
  trajectory::ClearanceSummary& c = r.clearance;
  c.evaluated = d.Get<std::uint8_t>() != 0;
  c.min_distance_m = d.Get<double>();
  c.t_min_s = d.Get<double>();
  c.nearest_component = d.GetString();
  c.collision = d.Get<std::uint8_t>() != 0;
  c.collision_component = d.GetString();
  c.collision_t_s = d.Get<double>();
  c.verdict.safe = d.Get<std::uint8_t>() != 0;
  c.verdict.first_failed = d.GetString();
  r.history.t_s = d.GetDoubles();
  const auto channels = d.Get<std::uint64_t>();
  for (std::uint64_t i = 0; i < channels; ++i) {
    trajectory::Channel channel;
    channel.name = d.GetString();
    channel.unit = d.GetString();
    channel.values = d.GetDoubles();
    r.history.channels.push_back(std::move(channel));
  }
  return r;
}

std::uint64_t HeaderHash(std::uint64_t spec_hash, std::uint64_t run_count) {
  return HashBytes(&run_count, 8, HashBytes(&spec_hash, 8, HashBytes(kMagic, 8)));
}

void WriteAll(int fd, const unsigned char* data, std::size_t size, const std::filesystem::path& path) {
  while (size > 0) {
    const ssize_t n = ::write(fd, data, size);
    if (n < 0) {
      if (errno == EINTR) continue;
      throw std::runtime_error(path.string() + ": write failed: " + std::strerror(errno));
    }
    data += n;
    size -= static_cast<std::size_t>(n);
  }
}

}  // namespace

std::optional<LogIndex> IndexCompletionLog(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  LogIndex index;
  unsigned char header[kHeaderBytes];
  if (!in.read(reinterpret_cast<char*>(header), kHeaderBytes) || std::memcmp(header, kMagic, 8) != 0) {
    throw std::runtime_error(path.string() + ": not a storesep completion log");
  }
  std::uint64_t header_hash = 0;
  std::memcpy(&index.spec_hash, header + 8, 8);
  std::memcpy(&index.run_count, header + 16, 8);
  std::memcpy(&header_hash, header + 24, 8);
  if (header_hash != HeaderHash(index.spec_hash, index.run_count)) {
    throw std::runtime_error(path.string() + ": damaged completion log header");
  }
  index.offset_of_run.assign(index.run_count, -1);
  index.valid_bytes = kHeaderBytes;
  std::vector<unsigned char> payload;
  while (true) {
    std::uint64_t fields[3];
    if (!in.read(reinterpret_cast<char*>(fields), sizeof fields)) break;
    const auto [magic, run_id, size] = std::tuple(fields[0], fields[1], fields[2]);
    if (magic != kRecordMagic || run_id >= index.run_count || size > kMaxPayload) break;
    payload.resize(size);
    std::uint64_t hash = 0;
    if (!in.read(reinterpret_cast<char*>(payload.data()), static_cast<std::streamsize>(size))) break;
    if (!in.read(reinterpret_cast<char*>(&hash), 8)) break;
    if (hash != HashBytes(payload.data(), payload.size(), HashBytes(fields, sizeof fields))) break;
    if (index.offset_of_run[run_id] < 0) {
      index.offset_of_run[run_id] = static_cast<std::int64_t>(index.valid_bytes);
      ++index.logged;
    } else {
      ++index.duplicates_ignored;
    }
    index.valid_bytes += kRecordOverhead + size;
  }
  return index;
}

RunOutcome ReadLoggedOutcome(std::istream& in, std::int64_t offset, const std::string& name) {
  in.clear();
  in.seekg(offset);
  std::uint64_t fields[3];
  if (!in.read(reinterpret_cast<char*>(fields), sizeof fields) || fields[0] != kRecordMagic || fields[2] > kMaxPayload) {
    throw std::runtime_error(name + ": damaged record at byte " + std::to_string(offset));
  }
  std::vector<unsigned char> payload(fields[2]);
  std::uint64_t hash = 0;
  in.read(reinterpret_cast<char*>(payload.data()), static_cast<std::streamsize>(payload.size()));
  in.read(reinterpret_cast<char*>(&hash), 8);
  if (!in || hash != HashBytes(payload.data(), payload.size(), HashBytes(fields, sizeof fields))) {
    throw std::runtime_error(name + ": damaged record at byte " + std::to_string(offset));
  }
  return {fields[1], DecodeResult(payload.data(), payload.size())};
}

CompletionLog::CompletionLog(const std::filesystem::path& path, std::uint64_t spec_hash, std::uint64_t run_count)
    : path_(path) {
  if (auto index = IndexCompletionLog(path)) {
    if (index->spec_hash != spec_hash || index->run_count != run_count) {
      throw std::runtime_error(path.string() + " belongs to a different study (spec hash " + HexOf(index->spec_hash) +
                               ", this spec " + HexOf(spec_hash) + "); remove it or choose another output");
    }
    existing_ = std::move(*index);
    fd_ = ::open(path.c_str(), O_WRONLY | O_CLOEXEC);
    if (fd_ < 0) throw std::runtime_error(path.string() + ": cannot open: " + std::strerror(errno));
    // Cut a torn tail so new records follow the last intact one.
    if (::ftruncate(fd_, static_cast<off_t>(existing_.valid_bytes)) != 0 ||
        ::lseek(fd_, 0, SEEK_END) < 0) {
      throw std::runtime_error(path.string() + ": cannot truncate: " + std::strerror(errno));
    }
  } else {
    fd_ = ::open(path.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
    if (fd_ < 0) throw std::runtime_error(path.string() + ": cannot create: " + std::strerror(errno));
    std::vector<unsigned char> header;
    Encoder e(header);
    for (char c : kMagic) e.Put(c);
    e.Put(spec_hash);
    e.Put(run_count);
    e.Put(HeaderHash(spec_hash, run_count));
    WriteAll(fd_, header.data(), header.size(), path_);
    ::fsync(fd_);
    existing_.spec_hash = spec_hash;
    existing_.run_count = run_count;
    existing_.offset_of_run.assign(run_count, -1);
    existing_.valid_bytes = kHeaderBytes;
  }
  last_sync_s_ = NowSeconds();
}

CompletionLog::~CompletionLog() {
  if (fd_ >= 0) {
    try {
      Flush(true);
    } catch (...) {
      // The destructor runs during unwinding too; the records already written stay valid.
    }
    ::close(fd_);
  }
}

void CompletionLog::Append(const RunOutcome& outcome) {
  std::vector<unsigned char> payload;
  EncodeResult(outcome.result, payload);
  const std::uint64_t fields[3] = {kRecordMagic, outcome.run_id, payload.size()};
  const std::uint64_t hash = HashBytes(payload.data(), payload.size(), HashBytes(fields, sizeof fields));
  Encoder e(buffer_);
  for (auto f : fields) e.Put(f);
  buffer_.insert(buffer_.end(), payload.begin(), payload.end());
  e.Put(hash);
}

void CompletionLog::Flush(bool sync) {
  if (!buffer_.empty()) {
    WriteAll(fd_, buffer_.data(), buffer_.size(), path_);
    buffer_.clear();
  }
  const double now = NowSeconds();
  if (sync || now - last_sync_s_ > 1.0) {
    ::fsync(fd_);
    last_sync_s_ = now;
  }
}

}  // namespace storesep::sweep
