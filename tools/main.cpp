#include <cstdio>
int main() { std::puts("kinsph: under construction"); return 0; }
