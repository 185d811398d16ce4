#!/usr/bin/python3
"""ctest ReplayPageInBrowser: `swarmbox render DIR --html FILE` in a real headless browser.

Runs paper/fig7, writes its replay page, opens it in Debian's chromium through chromedriver
(python3-selenium) and checks: the page loads without a script error and without any network
request; moving the time slider (a real click and real keys) changes the frame and the canvas;
the toggles change the canvas and turning one back restores it exactly; play advances time;
zoom and pan change the canvas and Fit restores it; hovering robot 2 while it avoids the circle
shows its pose, mode and speeds, matching trajectory.csv; #t=..&robot=..&view=.. opens there.

usage: replay_browser_test.py SWARMBOX_EXE. Exit 77 (skipped) when chromium, chromedriver or
selenium is missing, except under CI=true, where that is a failure.
"""
import csv
import math
import os
import shutil
import subprocess
import sys
import tempfile
import time

SKIP = 77
CHROMIUM = "/usr/bin/chromium"
CHROMEDRIVER = "/usr/bin/chromedriver"


def missing(what):
    if os.environ.get("CI") == "true":
        print(f"FAIL: {what} (CI=true: the browser test must run; scripts/install-deps.sh "
              "installs chromium chromium-driver python3-selenium)")
        sys.exit(1)
    print(f"SKIP: {what}")
    sys.exit(SKIP)


def check(condition, message):
    if not condition:
        print("FAIL: " + message)
        sys.exit(1)
    print("ok: " + message)


def main():
    if len(sys.argv) != 2:
        print(__doc__)
        return 2
    swarmbox = sys.argv[1]
    for path in (CHROMIUM, CHROMEDRIVER):
        if not os.access(path, os.X_OK):
            missing(f"{path} not found")
    try:
        from selenium import webdriver
        from selenium.webdriver.chrome.service import Service
        from selenium.webdriver.common.action_chains import ActionChains
        from selenium.webdriver.common.actions.wheel_input import ScrollOrigin
        from selenium.webdriver.common.by import By
        from selenium.webdriver.common.keys import Keys
    except ImportError as error:
        missing(f"python3-selenium: {error}")

    work = tempfile.mkdtemp(prefix="swarmbox-replay-")
    driver = None
    try:
        run_dir = os.path.join(work, "fig7")
        subprocess.run([swarmbox, "run", "paper/fig7", "-o", run_dir, "-q", "--no-png"],
                       check=True)
        page = os.path.join(work, "replay.html")
        result = subprocess.run([swarmbox, "render", run_dir, "--html", page],
                                check=True, capture_output=True, text=True)
        check(result.stdout.startswith("wrote " + page), "render --html says what it wrote")
        check(not os.path.exists(os.path.join(run_dir, "trajectory.png")),
              "--html alone writes no PNG")
        with open(page, encoding="utf-8") as f:
            html = f.read()
        check("http://" not in html and "https://" not in html,
              "the page names no network address")

        options = webdriver.ChromeOptions()
        options.binary_location = CHROMIUM
        for flag in ("--headless", "--no-sandbox", "--disable-gpu", "--disable-quic",
                     "--no-first-run", "--disable-background-networking",
                     "--disable-component-update", "--disable-sync",
                     "--disable-dev-shm-usage", "--window-size=1280,860",
                     "--force-device-scale-factor=1",
                     "--user-data-dir=" + os.path.join(work, "profile")):
            options.add_argument(flag)
        options.set_capability("goog:loggingPrefs", {"browser": "ALL"})
        driver = webdriver.Chrome(service=Service(CHROMEDRIVER), options=options)
        driver.set_page_load_timeout(60)
        driver.set_script_timeout(30)
        driver.get("file://" + page)
        deadline = time.time() + 30
        while time.time() < deadline:
            if driver.execute_script("return !!(window.swarmboxReplay && window.swarmboxReplay.ready)"):
                break
            time.sleep(0.1)
        check(driver.execute_script("return !!(window.swarmboxReplay && window.swarmboxReplay.ready)"),
              "the page's script ran")
        api = "window.swarmboxReplay"
        frames = driver.execute_script(f"return {api}.frames")
        check(frames == 3201, f"all 3201 samples of fig7 are frames (got {frames})")
        check(driver.execute_script("return performance.getEntriesByType('resource').length") == 0,
              "the page loaded nothing from anywhere")

        def pixels():
            # After two animation frames every redraw asked for has been drawn.
            driver.execute_async_script(
                "const done = arguments[0];"
                "requestAnimationFrame(() => requestAnimationFrame(() => done()));")
            return driver.execute_script("return document.getElementById('canvas').toDataURL()")

        def frame():
            return driver.execute_script(f"return {api}.frame()")

        start = pixels()
        check(frame() == 0, "the page opens at the first frame")
        slider = driver.find_element(By.ID, "slider")
        # A real click on the slider at three quarters of its width.
        ActionChains(driver).move_to_element_with_offset(
            slider, int(slider.size["width"] * 0.25), 0).click().perform()
        f = frame()
        check(0.6 * frames < f < 0.9 * frames, f"a click on the slider moves to its place (frame {f})")
        moved = pixels()
        check(moved != start, "moving the slider changes the canvas")
        slider.send_keys(Keys.END)
        check(frame() == frames - 1, "End on the slider goes to the last frame")
        slider.send_keys(Keys.HOME)
        check(frame() == 0 and pixels() == start, "Home returns to the first frame, same pixels")

        # Toggles: each changes the picture, and turning it back restores it exactly.
        driver.execute_script(f"{api}.setFrame(1200)")
        before = pixels()
        for toggle in ("show-trails", "show-edges", "show-obstacles", "show-ids"):
            box = driver.find_element(By.ID, toggle)
            box.click()
            changed = pixels()
            box.click()
            check(changed != before and pixels() == before, f"{toggle} changes the canvas and back")

        # Play advances time; pause stops it.
        driver.execute_script(f"{api}.setFrame(0)")
        driver.find_element(By.ID, "play").click()
        time.sleep(1.0)
        driver.find_element(By.ID, "play").click()
        played = frame()
        check(driver.execute_script(f"return {api}.playing()") is False and played > 10,
              f"play advances the frames and pause stops ({played} after 1 s at 8x)")

        # Hover robot 2 at t = 40.1 s, when it avoids the circle (fig7's first avoidance).
        hover_frame = 802
        driver.execute_script(f"{api}.setFrame({hover_frame})")
        canvas = driver.find_element(By.ID, "canvas")
        rect = driver.execute_script("return arguments[0].getBoundingClientRect().toJSON()", canvas)
        at = driver.execute_script(f"return {api}.robotClientPosition(2)")
        ActionChains(driver).move_to_element_with_offset(
            canvas, int(round(at["x"] - (rect["left"] + rect["width"] / 2))),
            int(round(at["y"] - (rect["top"] + rect["height"] / 2)))).perform()
        pixels()  # waits for the redraw that fills the readout
        readout = driver.find_element(By.ID, "readout").text
        print("readout:\n" + readout)
        with open(os.path.join(run_dir, "trajectory.csv"), newline="") as f:
            row = next(r for r in csv.DictReader(f)
                       if r["robot"] == "2" and abs(float(r["t"]) - 40.1) < 1e-6)
        check(row["mode"] == "avoid", "trajectory.csv: robot 2 avoids at t = 40.1 s")
        check(readout.startswith("robot 2"), "hovering robot 2 names it")
        check("mode: avoidance" in readout, "the readout shows its mode")

        def shown(label, unit):
            text = readout.split(label + " = ", 1)[1].split(" " + unit, 1)[0]
            return float(text.replace("\u2212", "-"))

        check(abs(shown("x", "m") - float(row["x"])) < 1.5e-3 and
              abs(shown("y", "m") - float(row["y"])) < 1.5e-3,
              "the readout's position is the recorded one")
        theta = math.degrees(math.remainder(float(row["theta"]), 2 * math.pi))
        shown_theta = float(readout.split("\u03b8 = ", 1)[1].split("\u00b0", 1)[0].replace("\u2212", "-"))
        check(abs(shown_theta - theta) < 0.06, f"the readout's heading is the recorded one ({theta:.2f} deg)")
        check(abs(shown("u", "m/s") - float(row["u"])) < 1.5e-3 and
              abs(shown("\u03c9", "rad/s") - float(row["omega"])) < 1.5e-3,
              "the readout's speeds are the recorded ones")
        check("command" in readout, "the readout shows the commanded speeds")

        # Zoom (wheel) and pan (drag) change the view; Fit restores it. The pointer leaves the
        # canvas first, so no robot is highlighted in `before`.
        ActionChains(driver).move_to_element(driver.find_element(By.ID, "play")).perform()
        check(driver.find_element(By.ID, "readout").text == "", "leaving the canvas hides the readout")
        before = pixels()
        ActionChains(driver).scroll_from_origin(ScrollOrigin.from_element(canvas), 0, -300).perform()
        zoomed = pixels()
        check(zoomed != before, "the wheel zooms")
        ActionChains(driver).drag_and_drop_by_offset(canvas, 120, 40).perform()
        check(pixels() != zoomed, "dragging pans")
        driver.find_element(By.ID, "fit").click()
        check(pixels() == before, "Fit returns to the whole run")

        # A link to a moment: #t=40.1&robot=2 opens at that frame with robot 2's readout.
        driver.get("about:blank")  # a new load, not a change of the hash only
        driver.get("file://" + page + "#t=40.1&robot=2&view=5,10,20,25")
        driver.execute_async_script(
            "const done = arguments[0];"
            "requestAnimationFrame(() => requestAnimationFrame(() => done()));")
        check(frame() == hover_frame, f"#t=40.1 opens at frame {hover_frame} ({frame()})")
        check(driver.find_element(By.ID, "readout").text == readout,
              "#robot=2 shows the same readout as hovering it")

        errors = [entry for entry in driver.get_log("browser") if entry["level"] == "SEVERE"]
        check(not errors, "no script errors: " + repr(errors))
    finally:
        if driver is not None:
            driver.quit()
        shutil.rmtree(work, ignore_errors=True)
    print("passed")
    return 0


if __name__ == "__main__":
    sys.exit(main())
