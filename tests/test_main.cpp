// The doctest runner. Seeded property tests read SCRIPTMOTION_SEED (default fixed), so a
// failure can be reproduced with the seed it prints.
#define DOCTEST_CONFIG_IMPLEMENT
#include <doctest/doctest.h>

int main(int argc, char** argv) {
    doctest::Context context(argc, argv);
    return context.run();
}
