#include "runtime/transport/vendor_log.h"

#include <algorithm>
#include <cctype>
#include <iostream>

namespace swarmrl::transport {

namespace {

bool contains(std::string_view text, std::string_view word) {
  return std::search(text.begin(), text.end(), word.begin(), word.end(), [](char a, char b) {
           return std::tolower(static_cast<unsigned char>(a)) ==
                  std::tolower(static_cast<unsigned char>(b));
         }) != text.end();
}

bool is_hex(char c) { return std::isxdigit(static_cast<unsigned char>(c)) != 0; }

// The longest run at `i` of hex groups separated by `sep`, each of at most
// `width` digits; returns its length when it has at least `groups` groups.
std::size_t guid_at(std::string_view s, std::size_t i, char sep, std::size_t width, int groups) {
  std::size_t j = i;
  int n = 0;
  while (j < s.size()) {
    std::size_t k = j;
    while (k < s.size() && k - j < width && is_hex(s[k])) ++k;
    if (k == j) break;
    ++n;
    j = k;
    if (j < s.size() && s[j] == sep && j + 1 < s.size() && is_hex(s[j + 1])) {
      ++j;
    } else {
      break;
    }
  }
  return n >= groups ? j - i : 0;
}

// What a message says without what varies between its repeats (numbers,
// addresses, ids, a hex dump after '<'): a flood of malformed packets, each
// logged with its own bytes, is one kind of message, not one per packet.
std::string text_kind(std::string_view message) {
  message = message.substr(0, message.find('<'));
  std::string kind;
  std::size_t i = 0;
  while (i < message.size() && kind.size() < 80) {
    while (i < message.size() && message[i] == ' ') ++i;
    std::size_t j = i;
    while (j < message.size() && message[j] != ' ') ++j;
    const std::string_view word = message.substr(i, j - i);
    if (!word.empty() && std::none_of(word.begin(), word.end(), [](char c) {
          return std::isdigit(static_cast<unsigned char>(c)) != 0 || c == ':' || c == '(' ||
                 c == '/';
        })) {
      if (!kind.empty()) kind += ' ';
      kind.append(word);
    }
    i = j;
  }
  return kind;
}

}  // namespace

std::string remote_participant_of(std::string_view message) {
  for (std::size_t i = 0; i < message.size(); ++i) {
    if (!is_hex(message[i]) || (i > 0 && is_hex(message[i - 1]))) continue;
    // Fast DDS: 12 bytes "01.0f.…"; Cyclone: four 32-bit words "…:…:…:…".
    if (const std::size_t n = guid_at(message, i, '.', 2, 12)) {
      return std::string(message.substr(i, n));
    }
    if (const std::size_t n = guid_at(message, i, ':', 8, 4)) {
      return std::string(message.substr(i, n));
    }
  }
  return {};
}

bool looks_like_security(std::string_view message) {
  for (const char* word : {"handshake", "authentic", "certificate", "permission", "access control",
                           "crypto", "security", "governance", "identity", "not allowed"}) {
    if (contains(message, word)) return true;
  }
  return false;
}

std::string security_summary_of(std::string_view message) {
  if (contains(message, "participant") && contains(message, "not allowed")) {
    return "a remote participant was not allowed to join (its credentials are not of this swarm)";
  }
  if (contains(message, "permission") || contains(message, "access") ||
      contains(message, "not allowed")) {
    return "refused by access control (the permissions of this swarm do not allow it)";
  }
  if (contains(message, "handshake") || contains(message, "authentic") ||
      contains(message, "certificate") || contains(message, "identity")) {
    return "a participant failed authentication and is ignored (no credentials, or a "
           "certificate of another CA)";
  }
  if (contains(message, "crypto") || contains(message, "decod") || contains(message, "encod")) {
    return "a message failed decryption or its integrity check and was dropped";
  }
  return "the DDS-Security plugins reported an error";
}

VendorLog::VendorLog(std::string process, std::string vendor, Sink sink, Clock clock)
    : process_(std::move(process)),
      vendor_(std::move(vendor)),
      sink_(sink ? std::move(sink) : Sink([](const std::string& line) { std::cerr << line; })),
      clock_(clock ? std::move(clock) : Clock([] { return std::chrono::steady_clock::now(); })) {}

bool VendorLog::due(const std::string& key, int& held_back) {
  const auto now = clock_();
  auto [it, fresh] = seen_.try_emplace(key, Seen{now, 0});
  if (fresh) {
    held_back = 0;
    return true;
  }
  if (now - it->second.last < kQuietPeriod) {
    ++it->second.held_back;
    return false;
  }
  held_back = it->second.held_back;
  it->second = Seen{now, 0};
  return true;
}

void VendorLog::report(std::string_view message, bool security) {
  security = security || looks_like_security(message);
  const std::string remote = security ? remote_participant_of(message) : std::string();
  std::string key = security ? "security " + remote : "text " + text_kind(message);
  std::string line;
  {
    std::lock_guard lock(mutex_);
    int held_back = 0;
    // Bounded whatever a flood sends: past kMaxKinds every new kind is one.
    if (seen_.size() >= kMaxKinds && !seen_.count(key)) key = "more kinds";
    if (!due(key, held_back)) return;
    const std::string more =
        held_back > 0 ? " (" + std::to_string(held_back) + " more since the last line)" : "";
    if (security) {
      line = process_ + ": DDS-Security: " + security_summary_of(message) +
             (remote.empty() ? "" : "; remote participant " + remote) + " [" + vendor_ +
             "; repeats hidden for " + std::to_string(kQuietPeriod.count()) + " s]" + more + "\n";
    } else {
      // Without a vendor's dump of the packet's bytes.
      std::string text(message.substr(0, std::min<std::size_t>(message.find('<'), 240)));
      while (!text.empty() && (text.back() == '\n' || text.back() == ' ')) text.pop_back();
      line = process_ + ": " + vendor_ + ": " + text + more + "\n";
    }
  }
  sink_(line);
}

void SharedLogSink::acquire(const std::string& process) {
  std::lock_guard lock(mutex_);
  if (count_++ == 0) {
    log_ = std::make_unique<VendorLog>(process, vendor_);
    install_(log_.get());
  }
}

void SharedLogSink::release() {
  std::lock_guard lock(mutex_);
  if (--count_ == 0) {
    install_(nullptr);
    log_.reset();
  }
}

std::string process_of(const std::string& participant_name, const std::string& partition) {
  const std::string suffix = " " + partition;
  if (!partition.empty() && participant_name.size() > suffix.size() &&
      participant_name.compare(participant_name.size() - suffix.size(), suffix.size(), suffix) ==
          0) {
    return participant_name.substr(0, participant_name.size() - suffix.size());
  }
  return participant_name;
}

}  // namespace swarmrl::transport
