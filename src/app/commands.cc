#include "src/app/commands.h"

#include "src/app/error_output.h"
#include "src/app/campaign_command.h"
#include "src/app/check_command.h"
#include "src/app/check_model_command.h"
#include "src/app/identify_command.h"
#include "src/app/list_command.h"
#include "src/app/margins_command.h"
#include "src/app/plot_command.h"
#include "src/app/render_command.h"
#include "src/app/report_command.h"
#include "src/app/run_command.h"

namespace cartpole {

void add_all_commands(CLI::App& app) {
  app.require_subcommand(1);
  add_error_format_option(app);  // first: the subcommands inherit its fall-through
  add_campaign_command(app);
  add_check_command(app);
  add_check_model_command(app);
  add_identify_command(app);
  add_list_command(app);
  add_margins_command(app);
  add_plot_command(app);
  add_render_command(app);
  add_report_command(app);  // after campaign: adds `campaign report` and --no-report
  add_run_command(app);
}

}  // namespace cartpole
