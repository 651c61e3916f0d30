#include "failure.hpp"

#include <unistd.h>

#include <cstdio>

#include "ccsim/campaign/errors.hpp"
#include "ccsim/render/image_io.hpp"
#include "ccsim/render/renderer.hpp"
#include "ccsim/outputs/output_dir.hpp"

int printScenarioErrors(const ccsim::scenario::ScenarioError& e) {
  for (const auto& m : e.messages()) std::fprintf(stderr, "%s\n", m.c_str());
  std::fprintf(stderr, "ccsim: invalid scenario (%zu problem%s)\n", e.messages().size(),
               e.messages().size() == 1 ? "" : "s");
  return kInvalid;
}

int failure(const std::exception_ptr& error, bool quiet) {
  try {
    std::rethrow_exception(error);
  } catch (const ccsim::outputs::Interrupted& e) {
    // Everything the command wrote is gone by now (the staging directory, the parents it created).
    std::fprintf(stderr, "%sccsim: interrupted at t = %.3f s\n", !quiet && ::isatty(STDERR_FILENO) ? "\n" : "",
                 e.time_s());
    return 128 + e.signal();
  } catch (const ccsim::campaign::SweepInterrupted& e) {
    std::fprintf(stderr, "ccsim: %s\n", e.what());
    return 128 + e.signal();
  } catch (const ccsim::scenario::ScenarioError& e) {
    return printScenarioErrors(e);
  } catch (const ccsim::campaign::CampaignError& e) {
    for (const auto& m : e.details()) std::fprintf(stderr, "%s\n", m.c_str());
    std::fprintf(stderr, "ccsim: %s\n", e.what());
    return e.kind() == ccsim::campaign::CampaignError::Kind::Usage ? kUsage : kInvalid;
  } catch (const ccsim::outputs::OutputDirError& e) {
    std::fprintf(stderr, "ccsim: %s\n", e.what());
    return kOutputDir;
  } catch (const ccsim::render::RenderError& e) {
    std::fprintf(stderr, "ccsim: render: %s\n", e.what());
    return kRuntime;
  } catch (const ccsim::render::OutputError& e) {
    std::fprintf(stderr, "ccsim: output: %s\n", e.what());
    return kRuntime;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "ccsim: %s\n", e.what());
    return kRuntime;
  } catch (...) {
    std::fprintf(stderr, "ccsim: unexpected error\n");
    return kRuntime;
  }
}
