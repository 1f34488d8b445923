#pragma once
// Test functions that need ../shared/data, or a facility a machine may lack (root, a loop device),
// run as their own CTest entry (tests/CMakeLists.txt: swaylab_separate_tests), where a QSKIP is
// reported as skipped rather than passed. In the executable's main entry they step aside:
// SWAYLAB_SEPARATE_ENTRY() at the top of such a function skips it there, naming the entry it has.
#include <QStringList>
#include <QtTest>

#define SWAYLAB_SEPARATE_ENTRY()                                                                        \
    do {                                                                                                \
        if (qEnvironmentVariable("SWAYLAB_SEPARATE_TESTS")                                              \
                .split(',')                                                                             \
                .contains(QString::fromLatin1(QTest::currentTestFunction())))                           \
            QSKIP("runs as its own CTest entry (<test>:<function>), where a skip is reported as such"); \
    } while (0)
