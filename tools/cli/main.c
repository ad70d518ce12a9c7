#include "cli.h"
#include "cli_output.h"

int main(int argc, char **argv)
{
    (void)cli_signals_install(); /* without handlers a stopped write still leaves no partial file */
    return dacvox_cli_run(argc, argv, stdout, stderr);
}
