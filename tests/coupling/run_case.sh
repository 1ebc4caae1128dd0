#!/bin/bash
# Run a validation case's Allrun on a copy in the test's scratch folder.
#   run_case.sh <case name under cases/> [Allrun arguments]
set -e
name=$1; shift
rm -rf "$CFDDEM_TEST_WORK/$name"
mkdir -p "$CFDDEM_TEST_WORK/cases"
rm -rf "$CFDDEM_TEST_WORK/cases/$name"
cp -r "$CFDDEM_ROOT/cases/$name" "$CFDDEM_TEST_WORK/cases/$name"
# the case scripts find etc/ and tools/ (cfddem.case) two levels up
ln -sfn "$CFDDEM_ROOT/etc" "$CFDDEM_TEST_WORK/etc"
ln -sfn "$CFDDEM_ROOT/tools" "$CFDDEM_TEST_WORK/tools"
exec "$CFDDEM_TEST_WORK/cases/$name/Allrun" "$@"
