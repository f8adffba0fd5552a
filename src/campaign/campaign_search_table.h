// The `searches` table of a campaign database (one row per grid point whose search concluded).
#pragma once

namespace cartpole {

extern const char* const kCreateSearchesTable;

}  // namespace cartpole
