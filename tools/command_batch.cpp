// cut_graph batch LIST [options]: the main job on many meshes, one JSON line per mesh. Each mesh runs
// in a child process of this program (a crash or a bad mesh stops only its line), up to --jobs at
// once; a mesh already in the output with exit code 0 is skipped, so a stopped batch resumes where it
// stopped. The lines are independent: --shard I/N takes every N-th mesh from the I-th, so one list can
// be split over the tasks of a cluster's job array.

#include "Command_registry.h"
#include "Report_json.h"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <set>
#include <sstream>
#include <string>
#include <vector>

extern char** environ;

namespace cut_graph_tool {
namespace {

struct Batch_job
{
  std::vector<std::string> meshes;
  std::vector<std::string> options; // for each main job
  std::string output_directory = "batch_output", results;
  long jobs = 1;
};

// The values of the options, filled by CLI11.
struct Batch_arguments
{
  std::string list, output_directory = "batch_output", results, shard;
  long jobs = 1;
};

// I/N into `shard` and `shards`. \throws Usage_error unless 0 <= I < N.
void parse_shard(const std::string& text, long& shard, long& shards)
{
  char slash = 0;
  std::istringstream in(text);
  if(!(in >> shard >> slash >> shards) || slash != '/' || !in.eof() || shards < 1 || shard < 0 || shard >= shards)
    throw Usage_error("needs I/N with 0 <= I < N, not '" + text + "'");
}

// The batch from the parsed arguments and the main job's options (after --): the meshes of the list
// that fall in the shard.
Batch_job make_batch(const Batch_arguments& arguments, const std::vector<std::string>& main_job_options)
{
  Batch_job job;
  job.options = main_job_options;
  job.jobs = arguments.jobs;
  job.output_directory = arguments.output_directory;
  job.results = arguments.results.empty()
                  ? (std::filesystem::path(job.output_directory) / "results.jsonl").string()
                  : arguments.results;
  long shard = 0, shards = 1;
  if(!arguments.shard.empty()) parse_shard(arguments.shard, shard, shards);
  std::ifstream list(arguments.list);
  if(!list) throw Usage_error("cannot read the list " + arguments.list);
  long rank = 0;
  for(std::string line; std::getline(list, line);)
  {
    if(line.empty() || line[0] == '#') continue;
    if(rank++ % shards == shard) job.meshes.push_back(line);
  }
  return job;
}

int run_batch(const Batch_job& job);

Command_run declare_batch(CLI::App& app)
{
  auto arguments = std::make_shared<Batch_arguments>();
  app.description("Runs the main job on every mesh named in LIST (one path a line; empty lines and lines starting\n"
                  "with # are skipped), each in its own process, and appends one JSON line per mesh to the results:\n"
                  "{\"mesh\", \"exit_code\", \"output\", \"report\" (the whole report) or \"error\" (its message)}.\n"
                  "After --, options given to every main job (e.g. -- --function eigen:2 --select l2).");
  app.footer("Exit codes: 0 every mesh succeeded, 1 some mesh failed (its line says why), 2 usage error,\n"
             "3 the results cannot be written.");
  app.add_option("LIST", arguments->list, "the file of mesh paths, one a line")->required();
  app.add_option("--jobs", arguments->jobs, "meshes run at once (default 1)")->type_name("N")->check(whole_number(1));
  app.add_option("--output-dir", arguments->output_directory,
                 "where each mesh's NAME.obj and NAME.json go (default: batch_output)")
    ->type_name("DIR");
  app.add_option("--results", arguments->results,
                 "the JSON lines (default: DIR/results.jsonl); meshes already there with exit\n"
                 "code 0 are skipped, so running the same command again resumes the batch")
    ->type_name("FILE");
  app.add_option("--shard", arguments->shard,
                 "only the meshes of rank I, I + N, I + 2N, ... in LIST (0 <= I < N): the lines\n"
                 "are independent, so the tasks of a job array can share one LIST\n"
                 "(e.g. --shard $SLURM_ARRAY_TASK_ID/$SLURM_ARRAY_TASK_COUNT)")
    ->type_name("I/N")
    ->check(checked_by([](const std::string& text) { long i = 0, n = 1; parse_shard(text, i, n); }, ""));
  return [arguments](const std::vector<std::string>& main_job_options) {
    return run_batch(make_batch(*arguments, main_job_options));
  };
}

// The meshes of the results file whose line says exit code 0.
std::set<std::string> finished_meshes(const std::string& results)
{
  std::set<std::string> done;
  std::ifstream in(results);
  for(std::string line; std::getline(in, line);)
  {
    const Json entry = Json::parse(line, nullptr, false);
    if(entry.is_object() && entry.value("exit_code", -1) == 0 && entry.contains("mesh"))
      done.insert(entry["mesh"].get<std::string>());
  }
  return done;
}

// Output names: the mesh's file name without extension, made unique by its rank in the list.
std::string output_stem(const Batch_job& job, std::size_t rank)
{
  const std::string name = std::filesystem::path(job.meshes[rank]).stem().string();
  return (std::filesystem::path(job.output_directory) / (std::to_string(rank) + "_" + name)).string();
}

pid_t start_main_job(const Batch_job& job, std::size_t rank)
{
  const std::string stem = output_stem(job, rank);
  std::vector<std::string> words{"/proc/self/exe", job.meshes[rank]};
  words.insert(words.end(), job.options.begin(), job.options.end());
  for(const std::string& w : {std::string("--quiet"), std::string("-o"), stem + ".obj", std::string("--report"),
                              stem + ".json"})
    words.push_back(w);
  std::vector<char*> argv;
  for(std::string& w : words) argv.push_back(&w[0]);
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, (stem + ".stderr").c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = -1;
  const int error = posix_spawn(&pid, "/proc/self/exe", &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  return error == 0 ? pid : -1;
}

// The JSON line of a finished mesh.
Json result_line(const Batch_job& job, std::size_t rank, int exit_code)
{
  const std::string stem = output_stem(job, rank);
  Json line = Json::object();
  line["mesh"] = job.meshes[rank];
  line["exit_code"] = exit_code;
  line["output"] = stem + ".obj";
  std::ifstream report(stem + ".json");
  std::stringstream text;
  text << report.rdbuf();
  if(exit_code == 0 && report)
    line["report"] = Json::parse(text.str(), nullptr, false);
  else
  {
    std::ifstream err(stem + ".stderr");
    std::stringstream message;
    message << err.rdbuf();
    line["error"] = message.str();
  }
  return line;
}

int run_batch(const Batch_job& job)
{
  std::error_code error;
  std::filesystem::create_directories(job.output_directory, error);
  const std::set<std::string> done = finished_meshes(job.results);
  std::ofstream results(job.results, std::ios::app);
  if(!results) throw std::runtime_error("cannot write the results " + job.results);
  std::map<pid_t, std::size_t> running;
  bool all_ok = true;
  auto wait_one = [&]() {
    int status = 0;
    const pid_t pid = ::wait(&status);
    if(pid <= 0 || !running.count(pid)) return;
    const int code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    all_ok = all_ok && code == 0;
    results << dump_json(result_line(job, running[pid], code), -1) << "\n" << std::flush;
    running.erase(pid);
  };
  for(std::size_t rank = 0; rank < job.meshes.size(); ++rank)
  {
    if(done.count(job.meshes[rank])) continue;
    while(long(running.size()) >= job.jobs) wait_one();
    const pid_t pid = start_main_job(job, rank);
    if(pid < 0) throw std::runtime_error("cannot start the main job on " + job.meshes[rank]);
    running[pid] = rank;
  }
  while(!running.empty()) wait_one();
  if(!results) throw std::runtime_error("writing the results " + job.results + " failed");
  return all_ok ? success : bad_input;
}

Command_registration batch_registration("batch", {"the main job on every mesh of a list, one JSON line each "
                                            "(resumable, --jobs N, --shard I/N)", declare_batch, true});

} // namespace
} // namespace cut_graph_tool
