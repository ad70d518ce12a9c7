#include "cli.h"

int main(int argc, char **argv) { return dacvox_cli_run(argc, argv, stdout, stderr); }
