// Appends that land whole or not at all: a write that fails part way (a full
// disk, a file size limit) is cut back to where the file ended, so progress.csv,
// result.jsonl and the events files never hold half a row (docs/design.md,
// "Run files").
#pragma once

#include <string>
#include <string_view>

namespace swarmrl::learner {

// Appends `bytes` to `path` (created if missing). False, with the reason in
// `error`, if it could not; the file is then as it was.
bool append_whole(const std::string& path, std::string_view bytes, std::string& error);

// Replaces `path`'s contents with `text` by a temporary file and a rename,
// so the file is either the old or the new one. False, with the reason, if
// it could not; `path` is then unchanged.
bool replace_whole(const std::string& path, std::string_view text, std::string& error);

}  // namespace swarmrl::learner
