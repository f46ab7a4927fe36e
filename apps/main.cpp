// coexplore: the command-line tool. Exit codes: 0 success, 2 usage error, 3 bad input,
// 4 internal error.
#include <CLI/CLI.hpp>

#include <iostream>

#include "commands.hpp"
#include "coexplore/util/error.hpp"

int main(int argc, char** argv) {
    CLI::App app{"coexplore: collaborative aerial-ground exploration (Wang et al., ISER 2018)"};
    app.require_subcommand(1);
    coex::cli::register_world(app);
    coex::cli::register_info(app);
    coex::cli::register_render(app);
    coex::cli::register_observe(app);
    coex::cli::register_field(app);
    coex::cli::register_field_bench(app);
    coex::cli::register_uav_plan(app);
    coex::cli::register_traj(app);
    coex::cli::register_run(app);
    coex::cli::register_paper(app);
    coex::cli::register_params(app);
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        if (e.get_exit_code() == 0) return app.exit(e);
        std::cerr << "coexplore: usage error: " << e.what() << " (see coexplore --help)\n";
        return 2;
    } catch (const coex::InputError& e) {
        std::cerr << "coexplore: error: " << e.what() << "\n";
        return 3;
    } catch (const std::exception& e) {
        std::cerr << "coexplore: internal error: " << e.what() << "\n";
        return 4;
    }
    return 0;
}
