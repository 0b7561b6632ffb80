"""JUnit XML results for the packages' plain unittest suites (catkin run_tests reads them).

A suite file puts this folder on sys.path and ends with
`sys.exit(junit_xml.main(sys.modules[__name__], "PACKAGE.NAME", "NAME"))`:
with `--xml RESULT.xml` it runs the module's tests, writes the XML and exits non-zero on a
failure; without it, unittest's own command line.
"""

import os
import sys
import time
import unittest
import xml.etree.ElementTree as ET


class _XmlResult(unittest.TextTestResult):
    def __init__(self, *a, **k):
        super().__init__(*a, **k)
        self.cases = []
        self._t0 = None

    def startTest(self, test):
        self._t0 = time.time()
        super().startTest(test)

    def _add(self, test, kind=None, text=""):
        self.cases.append((test, kind, text, time.time() - (self._t0 or time.time())))

    def addSuccess(self, test):
        super().addSuccess(test)
        self._add(test)

    def addFailure(self, test, err):
        super().addFailure(test, err)
        self._add(test, "failure", self._exc_info_to_string(err, test))

    def addError(self, test, err):
        super().addError(test, err)
        self._add(test, "error", self._exc_info_to_string(err, test))

    def addSkip(self, test, reason):
        super().addSkip(test, reason)
        self._add(test, "skipped", reason)

    def addSubTest(self, test, subtest, err):
        super().addSubTest(test, subtest, err)
        if err is not None:
            kind = "failure" if issubclass(err[0], test.failureException) else "error"
            self._add(subtest, kind, self._exc_info_to_string(err, test))


def write_junit(path, result, suite_name, module_name, total_time=0.0):
    ts = ET.Element("testsuite", name=suite_name, tests=str(len(result.cases)),
                    failures=str(sum(1 for c in result.cases if c[1] == "failure")),
                    errors=str(sum(1 for c in result.cases if c[1] == "error")),
                    skipped=str(sum(1 for c in result.cases if c[1] == "skipped")),
                    time="%.3f" % total_time)
    for test, kind, text, dt in result.cases:
        tid = test.id()
        if tid.startswith("__main__."):
            tid = module_name + "." + tid[len("__main__."):]
        cls, _, name = tid.rpartition(".")
        if " " in tid and not cls:  # subtests: "module.Class.test (params)"
            cls, name = tid, tid
        tc = ET.SubElement(ts, "testcase", classname=cls, name=name, time="%.3f" % dt)
        if kind in ("failure", "error"):
            msg = text.strip().splitlines()[-1][:200] if text else kind
            el = ET.SubElement(tc, kind, message=msg)
            el.text = text
        elif kind == "skipped":
            ET.SubElement(tc, "skipped", message=text)
    d = os.path.dirname(os.path.abspath(path))
    os.makedirs(d, exist_ok=True)
    ET.ElementTree(ts).write(path, encoding="utf-8", xml_declaration=True)


def run_with_xml(path, module, suite_name, module_name):
    suite = unittest.defaultTestLoader.loadTestsFromModule(module)
    runner = unittest.TextTestRunner(resultclass=_XmlResult, verbosity=2)
    t0 = time.time()
    result = runner.run(suite)
    write_junit(path, result, suite_name, module_name, total_time=time.time() - t0)
    return 0 if result.wasSuccessful() else 1


def main(module, suite_name, module_name):
    if "--xml" in sys.argv:
        i = sys.argv.index("--xml")
        if i + 1 >= len(sys.argv):
            return "--xml needs a file name"
        return run_with_xml(sys.argv[i + 1], module, suite_name, module_name)
    unittest.main(module=module)
    return 0
