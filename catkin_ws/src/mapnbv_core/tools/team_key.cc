// The team key file for signed team messages (security/team_auth.h):
//   mapnbv_team_key create PATH   a new file with one random key, mode 0600 (fails if PATH exists)
//   mapnbv_team_key rotate PATH   a new key in front (it signs), the old one kept (it verifies)
//   mapnbv_team_key check PATH    loads it as the robots do: mode, format; prints the key ids
//   mapnbv_team_key bench         microseconds to sign and to verify a message, per message size
// Copy the file to every robot (scp -p keeps its mode); after a rotation, once every robot has
// the new file, rotate again on all of them... or simply drop the old line.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "mapnbv/common/command_line.h"
#include "mapnbv/common/errors.h"
#include "mapnbv/security/team_auth.h"

using namespace mapnbv;

namespace {
const char* kUsage =
    "usage: mapnbv_team_key create PATH | rotate PATH | check PATH | bench\n"
    "The team key file of signed team messages: create a new one (mode 0600), rotate (a new signing\n"
    "key in front, the old one still verifies), check it as the robots load it, or time signing.\n";

int bench() {
  const std::string tmp = (std::filesystem::temp_directory_path() / ("mapnbv_bench_key_" + std::to_string(::getpid()))).string();
  TeamAuthConfig c;
  c.key_file = tmp;
  c.create_key = true;
  TeamAuth signer(c), verifier(c);
  std::filesystem::remove(tmp);
  std::printf("%12s %12s %14s %14s\n", "bytes", "messages", "sign us/msg", "verify us/msg");
  for (std::size_t size : {100u, 1000u, 10000u, 100000u, 1000000u}) {
    std::vector<std::uint8_t> msg(size, 7);
    const int n = size >= 100000 ? 200 : 5000;
    std::vector<Mac> macs(n);
    auto t0 = std::chrono::steady_clock::now();
    for (int i = 0; i < n; ++i) macs[i] = signer.sign("observations", msg);
    auto t1 = std::chrono::steady_clock::now();
    for (int i = 0; i < n; ++i) {
      AuthFields a;
      a.key_id = signer.signingKeyId();
      a.counter = signer.nextCounter();
      a.mac.assign(macs[i].begin(), macs[i].end());
      if (verifier.verify(0, "observations", a, msg) != Verdict::kAccepted) {
        std::fprintf(stderr, "bench: a signed message did not verify\n");
        return 1;
      }
    }
    auto t2 = std::chrono::steady_clock::now();
    std::printf("%12zu %12d %14.2f %14.2f\n", size, n, std::chrono::duration<double, std::micro>(t1 - t0).count() / n,
                std::chrono::duration<double, std::micro>(t2 - t1).count() / n);
  }
  std::printf("each signed message carries %zu bytes more (key id 4, counter 8, MAC length 4 + 32)\n", 4 + 8 + 4 + kMacBytes);
  return 0;
}
}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args;
  cli::Parser p(argc, argv, kUsage);
  while (p.next()) {
    if (p.positional()) args.push_back(p.flag());
    else p.unknown();
  }
  if (args.empty()) p.fail("a command is required (create, rotate, check or bench)");
  const std::string cmd = args[0];
  if (cmd == "bench") {
    if (args.size() != 1) p.fail("bench takes no PATH");
    return bench();
  }
  if (cmd != "create" && cmd != "rotate" && cmd != "check") p.fail("unknown command '" + cmd + "'");
  if (args.size() != 2) p.fail(cmd + " needs exactly one PATH");
  const std::string path = args[1];
  try {
    if (cmd == "create") {
      if (std::filesystem::exists(path)) throw InputError("team key file '" + path + "'", "exists already (rotate it instead)");
      TeamKeyring::loadOrCreate(path);
    } else if (cmd == "rotate") {
      TeamKeyring::rotate(path);
    }
    const TeamKeyring k = TeamKeyring::load(path);
    std::printf("%s: %zu key(s); signs with key %u", path.c_str(), k.keys().size(), k.signingKey().id);
    for (std::size_t i = 1; i < k.keys().size(); ++i) std::printf(", also verifies key %u", k.keys()[i].id);
    std::printf("\n");
  } catch (const InputError& e) {
    std::fprintf(stderr, "mapnbv_team_key: %s\n", e.what());
    return 1;
  }
  return 0;
}
