// The fishbone command (thin client over stdlib). Subcommands are added as they land.
#include <cstdio>
int main() { std::puts("fishbone " FISHBONE_VERSION); return 0; }
