// Signed team messages (security/team_auth.h): key file rules, MAC, replay window, roster,
// per-peer limits.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <chrono>
#include <filesystem>
#include <functional>
#include <thread>

#include "mapnbv/common/errors.h"
#include "mapnbv/security/team_auth.h"
#include "test_helpers.h"

using namespace mapnbv;

namespace {
std::string errorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TeamAuthConfig configWithKey(const std::string& path) {
  TeamAuthConfig c;
  c.key_file = path;
  c.create_key = true;
  return c;
}

std::vector<std::uint8_t> bytes(const std::string& s) { return std::vector<std::uint8_t>(s.begin(), s.end()); }

AuthFields signedBy(TeamAuth& a, const std::string& channel, const std::vector<std::uint8_t>& msg) {
  AuthFields f;
  f.key_id = a.signingKeyId();
  f.counter = a.nextCounter();
  const Mac m = a.sign(channel, msg);
  f.mac.assign(m.begin(), m.end());
  return f;
}
}  // namespace

TEST(TeamKeyring, CreatedFileIsPrivateAndLoadsTheSameKey) {
  const std::string path = test::tempDir("key") + "/sub/team.key";
  const TeamKeyring a = TeamKeyring::loadOrCreate(path);
  struct stat st;
  ASSERT_EQ(::stat(path.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0600u);
  const TeamKeyring b = TeamKeyring::loadOrCreate(path);  // exists: loaded, not replaced
  EXPECT_EQ(a.signingKey().bytes, b.signingKey().bytes);
}

TEST(TeamKeyring, ConcurrentCreatorsAgreeOnOneKey) {
  const std::string path = test::tempDir("key") + "/team.key";
  std::vector<TeamKeyring> got(8);
  std::vector<std::thread> threads;
  for (int i = 0; i < 8; ++i) threads.emplace_back([&, i] { got[i] = TeamKeyring::loadOrCreate(path); });
  for (auto& t : threads) t.join();
  for (const auto& k : got) EXPECT_EQ(k.signingKey().bytes, got[0].signingKey().bytes);
}

TEST(TeamKeyring, RefusesAFileOthersCanReadAndNamesIt) {
  const std::string path = test::writeFile(test::tempDir("key"), "team.key", TeamKeyring::format({TeamKeyring::randomKey(1)}));
  ::chmod(path.c_str(), 0644);
  const std::string e = errorOf([&] { TeamKeyring::load(path); });
  EXPECT_NE(e.find(path), std::string::npos) << e;
  EXPECT_NE(e.find("0644"), std::string::npos) << e;
  EXPECT_NE(e.find("chmod 600"), std::string::npos) << e;
  ::chmod(path.c_str(), 0600);
  EXPECT_EQ(errorOf([&] { TeamKeyring::load(path); }), "");
}

TEST(TeamKeyring, MalformedAndMissingFilesAreClearErrors) {
  const std::string dir = test::tempDir("key");
  auto load = [&](const std::string& text) {
    const std::string p = test::writeFile(dir, "k.key", text);
    ::chmod(p.c_str(), 0600);
    return errorOf([&] { TeamKeyring::load(p); });
  };
  EXPECT_NE(load("# nothing\n").find("holds no key"), std::string::npos);
  EXPECT_NE(load("1 abcd\n").find("hex digits, expected 64"), std::string::npos);
  EXPECT_NE(load("x " + std::string(64, 'a') + "\n").find("not an unsigned"), std::string::npos);
  EXPECT_NE(load("1 " + std::string(63, 'a') + "g\n").find("not a hex digit"), std::string::npos);
  EXPECT_NE(load("1 " + std::string(64, 'a') + "\n1 " + std::string(64, 'b') + "\n").find("listed twice"), std::string::npos);
  const std::string e = errorOf([&] { TeamKeyring::load(dir + "/missing.key"); });
  EXPECT_NE(e.find("missing.key"), std::string::npos) << e;
  EXPECT_NE(e.find("mapnbv_team_key create"), std::string::npos) << e;
}

TEST(TeamAuth, SignedMessagePassesOnceAndChangedBytesOrWrongKeyAreForged) {
  const std::string dir = test::tempDir("auth");
  TeamAuth team(configWithKey(dir + "/team.key"));
  TeamAuth receiver(configWithKey(dir + "/team.key"));
  TeamAuth stranger(configWithKey(dir + "/other.key"));
  const auto msg = bytes("robot 0 claims view 7");
  const AuthFields f = signedBy(team, "claims", msg);
  EXPECT_EQ(receiver.verify(0, "claims", f, msg), Verdict::kAccepted);
  EXPECT_EQ(receiver.verify(0, "claims", f, msg), Verdict::kReplayed);  // the same bytes again
  auto changed = msg;
  changed[6] = '1';
  AuthFields g = signedBy(team, "claims", msg);
  EXPECT_EQ(receiver.verify(0, "claims", g, changed), Verdict::kForged);
  EXPECT_EQ(receiver.verify(0, "beacons", signedBy(team, "claims", msg), msg), Verdict::kForged);  // other channel
  const AuthFields s = signedBy(stranger, "claims", msg);
  EXPECT_EQ(receiver.verify(0, "claims", s, msg), Verdict::kForged);  // key id 1 too, other bytes
  AuthFields none;
  EXPECT_EQ(receiver.verify(0, "claims", none, msg), Verdict::kUnsigned);
  EXPECT_EQ(receiver.counts().accepted, 1u);
  EXPECT_EQ(receiver.counts().replayed, 1u);
  EXPECT_EQ(receiver.counts().forged, 3u);
  EXPECT_EQ(receiver.counts().unsigned_, 1u);
}

TEST(TeamAuth, RosterDropsOtherIdsAndUnsignedMayPassWhenNotRequired) {
  const std::string dir = test::tempDir("auth");
  TeamAuthConfig c = configWithKey(dir + "/team.key");
  c.roster = {0, 1};
  TeamAuth team(c);
  const auto msg = bytes("beacon");
  EXPECT_EQ(team.verify(7, "beacons", signedBy(team, "beacons", msg), msg), Verdict::kNotInRoster);
  EXPECT_EQ(team.verify(1, "beacons", signedBy(team, "beacons", msg), msg), Verdict::kAccepted);
  c.require_signatures = false;
  TeamAuth lax(c);
  EXPECT_EQ(lax.verify(1, "beacons", AuthFields{}, msg), Verdict::kAccepted);
  EXPECT_EQ(lax.counts().accepted_unsigned, 1u);
}

TEST(TeamAuth, BothKeysVerifyDuringAKeyChange) {
  const std::string path = test::tempDir("auth") + "/team.key";
  TeamAuth old_team(configWithKey(path));
  TeamKeyring::rotate(path);
  TeamAuth new_team(configWithKey(path));
  EXPECT_NE(new_team.signingKeyId(), old_team.signingKeyId());
  const auto msg = bytes("observation");
  EXPECT_EQ(new_team.verify(0, "observations", signedBy(old_team, "observations", msg), msg), Verdict::kAccepted);
  EXPECT_EQ(new_team.verify(1, "observations", signedBy(new_team, "observations", msg), msg), Verdict::kAccepted);
  TeamKeyring::rotate(path);  // the oldest key goes
  TeamAuth newest(configWithKey(path));
  EXPECT_EQ(newest.verify(0, "observations", signedBy(old_team, "observations", msg), msg), Verdict::kForged);
}

TEST(TeamAuth, CountersRiseAcrossARestart) {
  const std::string path = test::tempDir("auth") + "/team.key";
  std::uint64_t last = 0;
  for (int run = 0; run < 3; ++run) {
    // A restart takes far longer than the 100 us the counter can run ahead of the clock here.
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
    TeamAuth a(configWithKey(path));  // a restarted robot: no memory of its old counter
    for (int i = 0; i < 100; ++i) {
      const std::uint64_t c = a.nextCounter();
      EXPECT_GT(c, last);
      last = c;
    }
  }
}

TEST(ReplayWindow, ReorderedWithinTheWindowPassOnceOlderNever) {
  ReplayWindow w;
  EXPECT_TRUE(w.accept(100));
  EXPECT_TRUE(w.accept(105));
  EXPECT_TRUE(w.accept(103));   // late, inside the window
  EXPECT_FALSE(w.accept(103));  // again
  EXPECT_FALSE(w.accept(105));
  EXPECT_TRUE(w.accept(200));
  EXPECT_FALSE(w.accept(136));  // 64 behind the highest
  EXPECT_TRUE(w.accept(137));
  EXPECT_TRUE(w.accept(1000000));
  EXPECT_FALSE(w.accept(200));
}

TEST(PeerRateLimiter, BurstThenRate) {
  PeerRateLimiter r(10.0, 1e6, 2.0);  // 10 msg/s, bursts of 20
  int passed = 0;
  for (int i = 0; i < 100; ++i) passed += r.admit(0.0, 10);
  EXPECT_EQ(passed, 20);
  passed = 0;
  for (int i = 0; i < 100; ++i) passed += r.admit(1.0 + i * 1e-4, 10);  // one second later: 10 more
  EXPECT_EQ(passed, 10);
  PeerRateLimiter bytes(1000.0, 1000.0, 1.0);  // 1 kB/s
  EXPECT_TRUE(bytes.admit(0.0, 600));
  EXPECT_FALSE(bytes.admit(0.0, 600));
  EXPECT_TRUE(bytes.admit(0.6, 600));
}

TEST(TeamAuth, ObservationCapKeepsTheFirstPerPeer) {
  const std::string path = test::tempDir("auth") + "/team.key";
  TeamAuthConfig c = configWithKey(path);
  c.max_observations_per_peer = 3;
  TeamAuth a(c);
  for (int i = 0; i < 3; ++i) EXPECT_TRUE(a.admitObservation(1));
  EXPECT_FALSE(a.admitObservation(1));
  EXPECT_TRUE(a.admitObservation(2));  // per peer
  EXPECT_EQ(a.counts().over_cap, 1u);
}

TEST(TeamAuthConfig, RequiresAKeyFileWhenSignaturesAreRequired) {
  const std::string dir = test::tempDir("auth");
  auto parse = [&](const std::string& yaml) {
    return errorOf([&] {
      ConfigReader r = ConfigReader::fromFile(test::writeFile(dir, "s.yaml", yaml));
      TeamAuthConfig::fromConfig(r);
    });
  };
  EXPECT_NE(parse("require_signatures: true\n").find("key_file"), std::string::npos);
  EXPECT_EQ(parse("require_signatures: false\n"), "");
  EXPECT_NE(parse("key_file: k\nroster: [0, 1.5]\n").find("roster"), std::string::npos);
  EXPECT_NE(parse("key_file: k\nmax_rate: 3\n").find("max_rate"), std::string::npos);
}
