// Writing output files so that a crash, a full disk or a failed encoder never leaves a
// half-written image under the final name (a later run or a validation tool would take it
// for a finished result).
#pragma once

#include <functional>
#include <string>

namespace aperture {

/// Creates missing parent folders of `path`, then calls `writer` with a temporary name in
/// the same folder (`<path>.tmp-<pid>-<n>`, unique to this call, so that concurrent writers of
/// one path, in this process or others, never share a temporary) and renames that file over `path`
/// once `writer` returns. If `writer` throws, or leaves no file behind, or the rename fails, the
/// temporary is removed, `path` is left as it was, and the error propagates (writer exceptions are
/// rethrown unchanged; our own failures are std::runtime_error naming the path).
void WriteFileAtomically(const std::string& path,
                         const std::function<void(const std::string& tmpPath)>& writer);

/// A fresh temporary name for `path`, as WriteFileAtomically uses: `<path>.tmp-<pid>-<n>`
/// with n counting the calls of this process.
std::string TemporaryPathFor(const std::string& path);

}  // namespace aperture
