#include "mapnbv/security/team_auth.h"

#include <fcntl.h>
#include <openssl/core_names.h>
#include <openssl/crypto.h>
#include <openssl/evp.h>
#include <openssl/rand.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "mapnbv/common/errors.h"

namespace mapnbv {
namespace {

std::string what(const std::string& path) { return "team key file '" + path + "'"; }

int hexDigit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

std::vector<TeamKey> parseKeys(const std::string& text, const std::string& path) {
  std::vector<TeamKey> keys;
  std::istringstream in(text);
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    const auto hash = line.find('#');
    if (hash != std::string::npos) line.resize(hash);
    std::istringstream fields(line);
    std::string id, hex, extra;
    if (!(fields >> id)) continue;
    const std::string where = what(path) + " line " + std::to_string(n);
    if (!(fields >> hex) || (fields >> extra))
      throw InputError(where, "expected '<key id> <64 hex digits>'");
    TeamKey k;
    try {
      std::size_t used = 0;
      const unsigned long v = std::stoul(id, &used);
      if (used != id.size() || v > 0xffffffffUL) throw std::invalid_argument(id);
      k.id = static_cast<std::uint32_t>(v);
    } catch (const std::exception&) {
      throw InputError(where, "key id '" + id + "' is not an unsigned 32-bit integer");
    }
    if (hex.size() != 2 * kTeamKeyBytes)
      throw InputError(where, "key has " + std::to_string(hex.size()) + " hex digits, expected " +
                                  std::to_string(2 * kTeamKeyBytes) + " (32 bytes)");
    for (std::size_t b = 0; b < kTeamKeyBytes; ++b) {
      const int hi = hexDigit(hex[2 * b]), lo = hexDigit(hex[2 * b + 1]);
      if (hi < 0 || lo < 0) throw InputError(where, "key has a character that is not a hex digit");
      k.bytes[b] = static_cast<std::uint8_t>(hi * 16 + lo);
    }
    for (const auto& other : keys)
      if (other.id == k.id) throw InputError(where, "key id " + id + " is listed twice");
    keys.push_back(k);
  }
  if (keys.empty()) throw InputError(what(path), "holds no key (expected lines '<key id> <64 hex digits>')");
  return keys;
}

// Writes `text` to a new file at `path` with mode 0600, atomically and without replacing one
// that exists (another robot's nodes may be creating it at the same moment). False if it exists.
bool createExclusive(const std::string& path, const std::string& text) {
  std::error_code ec;
  const std::filesystem::path parent = std::filesystem::path(path).parent_path();
  if (!parent.empty()) {
    std::filesystem::create_directories(parent, ec);
    if (ec) throw InputError(what(path), "cannot create its folder: " + ec.message());
  }
  std::uint8_t r[8];
  RAND_bytes(r, sizeof r);
  std::ostringstream tmp_name;
  tmp_name << path << ".tmp." << getpid() << "." << std::hex << *reinterpret_cast<std::uint64_t*>(r);
  const std::string tmp = tmp_name.str();
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0600);
  if (fd < 0) throw InputError(what(path), std::string("cannot create it: ") + std::strerror(errno));
  const bool written = ::write(fd, text.data(), text.size()) == static_cast<ssize_t>(text.size()) && ::fsync(fd) == 0;
  ::close(fd);
  if (!written) {
    ::unlink(tmp.c_str());
    throw InputError(what(path), "cannot write it");
  }
  const int linked = ::link(tmp.c_str(), path.c_str());
  const int err = errno;
  ::unlink(tmp.c_str());
  if (linked == 0) return true;
  if (err == EEXIST) return false;
  throw InputError(what(path), std::string("cannot create it: ") + std::strerror(err));
}

EVP_MAC* hmacAlgorithm() {
  static EVP_MAC* mac = EVP_MAC_fetch(nullptr, "HMAC", nullptr);
  if (!mac) throw InputError("OpenSSL", "HMAC is not available in libcrypto");
  return mac;
}

}  // namespace

TeamKeyring TeamKeyring::load(const std::string& path) {
  struct stat st;
  if (::stat(path.c_str(), &st) != 0)
    throw InputError(what(path), std::string("cannot be read: ") + std::strerror(errno) +
                                     " (create one with: mapnbv_team_key create '" + path + "')");
  if (!S_ISREG(st.st_mode)) throw InputError(what(path), "is not a regular file");
  if (st.st_mode & 077) {
    char mode[8];
    std::snprintf(mode, sizeof mode, "%04o", static_cast<unsigned>(st.st_mode & 07777));
    throw InputError(what(path), std::string("has mode ") + mode +
                                     ": group or others can read or change it; expected 0600 (chmod 600 '" + path + "')");
  }
  std::ifstream f(path);
  if (!f) throw InputError(what(path), "cannot be opened");
  std::stringstream text;
  text << f.rdbuf();
  TeamKeyring k;
  k.keys_ = parseKeys(text.str(), path);
  k.path_ = path;
  return k;
}

TeamKey TeamKeyring::randomKey(std::uint32_t id) {
  TeamKey k;
  k.id = id;
  if (RAND_bytes(k.bytes.data(), static_cast<int>(k.bytes.size())) != 1)
    throw InputError("OpenSSL", "RAND_bytes could not make a key");
  return k;
}

std::string TeamKeyring::format(const std::vector<TeamKey>& keys) {
  std::ostringstream s;
  s << "# MAP-NBV team key file (mapnbv_team_key): '<key id> <hex>'; the first signs, all verify.\n";
  for (const auto& k : keys) {
    s << k.id << " ";
    for (auto b : k.bytes) {
      char h[3];
      std::snprintf(h, sizeof h, "%02x", b);
      s << h;
    }
    s << "\n";
  }
  return s.str();
}

TeamKeyring TeamKeyring::loadOrCreate(const std::string& path) {
  if (!std::filesystem::exists(path)) createExclusive(path, format({randomKey(1)}));
  return load(path);
}

void TeamKeyring::rotate(const std::string& path) {
  const TeamKeyring old = load(path);
  std::uint32_t id = 0;
  for (const auto& k : old.keys()) id = std::max(id, k.id);
  std::vector<TeamKey> keys{randomKey(id + 1), old.keys().front()};
  const std::string tmp = path + ".rotate";
  std::filesystem::remove(tmp);
  if (!createExclusive(tmp, format(keys))) throw InputError(what(path), "a rotation is already in progress");
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) throw InputError(what(path), "cannot replace it: " + ec.message());
}

const TeamKey* TeamKeyring::find(std::uint32_t id) const {
  for (const auto& k : keys_)
    if (k.id == id) return &k;
  return nullptr;
}

Mac computeMac(const TeamKey& key, const std::string& channel, const std::uint8_t* data, std::size_t size) {
  EVP_MAC_CTX* ctx = EVP_MAC_CTX_new(hmacAlgorithm());
  char digest[] = "SHA256";
  OSSL_PARAM params[] = {OSSL_PARAM_construct_utf8_string(OSSL_MAC_PARAM_DIGEST, digest, 0), OSSL_PARAM_construct_end()};
  Mac out{};
  std::size_t len = 0;
  const unsigned char zero = 0;
  const bool ok = ctx && EVP_MAC_init(ctx, key.bytes.data(), key.bytes.size(), params) == 1 &&
                  EVP_MAC_update(ctx, reinterpret_cast<const unsigned char*>(channel.data()), channel.size()) == 1 &&
                  EVP_MAC_update(ctx, &zero, 1) == 1 && EVP_MAC_update(ctx, data, size) == 1 &&
                  EVP_MAC_final(ctx, out.data(), &len, out.size()) == 1 && len == out.size();
  EVP_MAC_CTX_free(ctx);
  if (!ok) throw InputError("OpenSSL", "HMAC-SHA256 failed");
  return out;
}

bool macEquals(const std::uint8_t* a, const std::uint8_t* b, std::size_t size) { return CRYPTO_memcmp(a, b, size) == 0; }

bool ReplayWindow::accept(std::uint64_t counter) {
  if (!any_ || counter > highest_) {
    const std::uint64_t shift = any_ ? counter - highest_ : 64;
    seen_ = shift >= 64 ? 0 : seen_ << shift;
    seen_ |= 1;
    highest_ = counter;
    any_ = true;
    return true;
  }
  const std::uint64_t age = highest_ - counter;
  if (age >= 64) return false;
  const std::uint64_t bit = std::uint64_t{1} << age;
  if (seen_ & bit) return false;
  seen_ |= bit;
  return true;
}

PeerRateLimiter::PeerRateLimiter(double messages_per_s, double bytes_per_s, double burst_seconds)
    : rate_msgs_(messages_per_s), rate_bytes_(bytes_per_s), cap_msgs_(messages_per_s * burst_seconds),
      cap_bytes_(bytes_per_s * burst_seconds), msgs_(cap_msgs_), bytes_(cap_bytes_) {}

bool PeerRateLimiter::admit(double now_s, std::size_t bytes) {
  if (last_ >= 0 && now_s > last_) {
    msgs_ = std::min(cap_msgs_, msgs_ + (now_s - last_) * rate_msgs_);
    bytes_ = std::min(cap_bytes_, bytes_ + (now_s - last_) * rate_bytes_);
  }
  last_ = std::max(last_, now_s);
  // A message larger than the whole burst passes only into a full bucket (it is not starved).
  const double b = std::min(static_cast<double>(bytes), cap_bytes_);
  if (msgs_ < 1.0 || bytes_ < b) return false;
  msgs_ -= 1.0;
  bytes_ -= b;
  return true;
}

TeamAuthConfig TeamAuthConfig::fromConfig(ConfigReader& r) {
  TeamAuthConfig c;
  r.get("require_signatures", &c.require_signatures);
  r.get("key_file", &c.key_file);
  r.get("create_key", &c.create_key);
  std::vector<double> roster;
  r.get("roster", &roster);
  for (double id : roster) {
    if (id < 0 || id != static_cast<int>(id)) r.fail("roster", "expected robot IDs (integers >= 0)");
    c.roster.push_back(static_cast<int>(id));
  }
  r.get("max_messages_per_s", &c.max_messages_per_s);
  r.get("max_bytes_per_s", &c.max_bytes_per_s);
  r.get("burst_seconds", &c.burst_seconds);
  r.get("max_observations_per_peer", &c.max_observations_per_peer);
  r.rejectUnknownKeys();
  r.checkPositive("max_messages_per_s", c.max_messages_per_s);
  r.checkPositive("max_bytes_per_s", c.max_bytes_per_s);
  r.checkPositive("burst_seconds", c.burst_seconds);
  r.checkRange("max_observations_per_peer", c.max_observations_per_peer, 1, 10000000);
  if (c.require_signatures && c.key_file.empty())
    r.fail("key_file", "is empty, but require_signatures is true: give the team key file (mapnbv_team_key create PATH)");
  return c;
}

const char* verdictName(Verdict v) {
  switch (v) {
    case Verdict::kAccepted: return "accepted";
    case Verdict::kUnsigned: return "unsigned";
    case Verdict::kForged: return "forged (wrong key or changed bytes)";
    case Verdict::kReplayed: return "replayed (an old counter)";
    case Verdict::kNotInRoster: return "from an ID outside the roster";
  }
  return "?";
}

TeamAuth::TeamAuth(const TeamAuthConfig& config) : config_(config), roster_(config.roster.begin(), config.roster.end()) {
  if (!config.key_file.empty())
    keyring_ = config.create_key ? TeamKeyring::loadOrCreate(config.key_file) : TeamKeyring::load(config.key_file);
}

std::uint64_t TeamAuth::nextCounter() {
  const std::uint64_t now_us = static_cast<std::uint64_t>(
      std::chrono::duration_cast<std::chrono::microseconds>(std::chrono::system_clock::now().time_since_epoch()).count());
  last_counter_ = std::max(last_counter_ + 1, now_us);
  return last_counter_;
}

Mac TeamAuth::sign(const std::string& channel, const std::vector<std::uint8_t>& signed_bytes) const {
  if (!canSign()) throw InputError("security.key_file", "no team key loaded: cannot sign");
  return computeMac(keyring_.signingKey(), channel, signed_bytes.data(), signed_bytes.size());
}

Verdict TeamAuth::verify(int sender, const std::string& channel, const AuthFields& auth,
                         const std::vector<std::uint8_t>& signed_bytes) {
  Verdict v = Verdict::kAccepted;
  if (!inRoster(sender)) {
    v = Verdict::kNotInRoster;
  } else if (auth.mac.empty()) {
    v = config_.require_signatures ? Verdict::kUnsigned : Verdict::kAccepted;
    if (!config_.require_signatures) ++counts_.accepted_unsigned;  // let through, but counted
  } else {
    const TeamKey* key = keyring_.find(auth.key_id);
    if (!key || auth.mac.size() != kMacBytes) {
      v = Verdict::kForged;
    } else {
      const Mac m = computeMac(*key, channel, signed_bytes.data(), signed_bytes.size());
      if (!macEquals(m.data(), auth.mac.data(), kMacBytes)) v = Verdict::kForged;
      else if (!windows_[{sender, channel}].accept(auth.counter)) v = Verdict::kReplayed;
    }
  }
  switch (v) {
    case Verdict::kAccepted: ++counts_.accepted; break;
    case Verdict::kUnsigned: ++counts_.unsigned_; break;
    case Verdict::kForged: ++counts_.forged; break;
    case Verdict::kReplayed: ++counts_.replayed; break;
    case Verdict::kNotInRoster: ++counts_.not_in_roster; break;
  }
  return v;
}

bool TeamAuth::admitRate(int sender, double now_s, std::size_t bytes) {
  auto it = rates_.find(sender);
  if (it == rates_.end())
    it = rates_.emplace(sender, PeerRateLimiter(config_.max_messages_per_s, config_.max_bytes_per_s, config_.burst_seconds)).first;
  if (it->second.admit(now_s, bytes)) return true;
  ++counts_.over_rate;
  return false;
}

bool TeamAuth::admitObservation(int sender) {
  int& n = observations_[sender];
  if (n >= config_.max_observations_per_peer) {
    ++counts_.over_cap;
    return false;
  }
  ++n;
  return true;
}

}  // namespace mapnbv
