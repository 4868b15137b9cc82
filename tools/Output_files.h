// The outputs of one run as one set: each file is written to a temporary file in its target's
// folder, and only when all are written are they renamed over their targets. A failure leaves
// none of the set behind (the temporaries are removed, and so are the targets already renamed).

#ifndef SMCG_TOOLS_OUTPUT_FILES_H
#define SMCG_TOOLS_OUTPUT_FILES_H

#include <atomic>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

#include <unistd.h>

namespace cut_graph_tool {

/// An output could not be written: the program exits with code 3.
struct Output_error : std::runtime_error
{
  using std::runtime_error::runtime_error;
};

class Output_files
{
public:
  Output_files() = default;
  Output_files(const Output_files&) = delete;
  Output_files& operator=(const Output_files&) = delete;
  /// Removes the temporaries of a set that was not committed.
  ~Output_files() { discard(); }

  /// Writes `write(std::ostream&)` (the stream set to `precision` digits) to a temporary file
  /// beside `target`. \throws Output_error if it cannot be created or written (the set is discarded),
  /// or if `target` is already an output of the set; rethrows what `write` throws.
  template <class Writer>
  void write(const std::string& target, Writer write_to, int precision = 17)
  {
    namespace fs = std::filesystem;
    for(const File& file : files_)
      if(fs::path(file.target).lexically_normal() == fs::path(target).lexically_normal())
        fail("'" + target + "' is given for two outputs");
    static std::atomic<unsigned long> counter(0);
    const fs::path path(target);
    File file{target, (path.parent_path() / ("." + path.filename().string() + ".tmp-" +
                                            std::to_string(static_cast<long>(::getpid())) + "-" +
                                            std::to_string(counter++))).string()};
    std::ofstream out(file.temporary, std::ios::out | std::ios::trunc | std::ios::binary);
    if(!out)
      fail("cannot create a file in the folder of '" + target + "'");
    files_.push_back(file);
    out.precision(precision);
    try { write_to(out); }
    catch(...) { out.close(); discard(); throw; }
    out.close();
    if(out.fail())
      fail("writing '" + target + "' failed (disk full?)");
  }

  /// Renames every temporary over its target. \throws Output_error if one cannot be renamed (a
  /// folder in the way, say): the targets already renamed and the temporaries are then removed.
  void commit()
  {
    namespace fs = std::filesystem;
    for(const File& file : files_)
      if(fs::is_directory(file.target))
        fail("cannot write '" + file.target + "': it is a folder");
    for(std::size_t i = 0; i < files_.size(); ++i)
    {
      std::error_code error;
      fs::rename(files_[i].temporary, files_[i].target, error);
      if(error)
      {
        const std::string message = "cannot write '" + files_[i].target + "': " + error.message();
        for(std::size_t j = 0; j < i; ++j)
          fs::remove(files_[j].target, error);
        fail(message);
      }
      files_[i].temporary.clear();
    }
    files_.clear();
  }

private:
  struct File
  {
    std::string target, temporary;
  };

  void discard()
  {
    for(const File& file : files_)
      if(!file.temporary.empty())
      {
        std::error_code ignored;
        std::filesystem::remove(file.temporary, ignored);
      }
    files_.clear();
  }

  [[noreturn]] void fail(const std::string& message)
  {
    discard();
    throw Output_error(message);
  }

  std::vector<File> files_;
};

} // namespace cut_graph_tool

#endif // SMCG_TOOLS_OUTPUT_FILES_H
