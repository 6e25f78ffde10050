// The public interface of the silo campaign (docs/campaign.md): the spec and its runs
// (campaign_spec.hpp), running them over MPI ranks or local processes (campaign_runner.hpp) and
// the merged, distribution-independent result (campaign_merge.hpp).
#pragma once

#include "validation/campaign/campaign_merge.hpp"   // IWYU pragma: export
#include "validation/campaign/campaign_runner.hpp"  // IWYU pragma: export
#include "validation/campaign/campaign_spec.hpp"    // IWYU pragma: export
