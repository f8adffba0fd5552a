// libFuzzer target: CampaignDatabase::open_existing() on arbitrary bytes as DIR/campaign.sqlite,
// then what `campaign show`, `merge` and `report` read from it: every record, the list-valued
// meta entries and the summary. A cartpole::Error is a clean rejection; anything else (a crash,
// a sanitizer report, an exception of another type) is a finding. The seeds are small real
// databases (tests/fuzz/corpus/campaign_database/), so mutations reach past SQLite's header.
#include <filesystem>

#include "src/campaign/campaign_database.h"
#include "src/campaign/campaign_summary.h"
#include "cartpole/core/error.h"
#include "tests/fuzz/fuzz_scratch.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::filesystem::path directory = cartpole::fuzz::scratch_dir();
  // SQLite's journal from an earlier input must not be replayed into this one.
  std::error_code ignored;
  for (const char* suffix : {"-journal", "-wal", "-shm"}) {
    std::filesystem::remove(directory / (std::string("campaign.sqlite") + suffix), ignored);
  }
  cartpole::fuzz::write_file(directory / "campaign.sqlite", cartpole::fuzz::as_text(data, size));
  try {
    const cartpole::CampaignDatabase database = cartpole::CampaignDatabase::open_existing(directory.string());
    (void)database.records();
    (void)database.finished();
    for (const char* key : {"axes", "metrics", "pass_statuses", "pass_bounds"}) (void)database.meta_lines(key);
    (void)cartpole::campaign_summary(database);
  } catch (const cartpole::Error&) {
  }
  return 0;
}
