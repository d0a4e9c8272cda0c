"""Check the built documentation: every internal link resolves, and two pages render in a browser.

Run after ``python -m sphinx -W -b html docs docs/_build/html``:

    python docs/check_site.py docs/_build/html [--screenshots DIR]

* **Links**: every ``href`` and ``src`` of every built page that points inside the site must name a
  file that exists and, with a ``#fragment``, an ``id`` on that page (Sphinx's ``-W`` catches the
  cross-references it resolves itself; this catches the rest, such as raw links in Markdown).
* **Screenshots**: headless Chromium (``apt-get install chromium``) opens the index and one gallery
  example (the ILS approach, in a window tall enough for its first figure) and saves ``index.png``
  and ``gallery.png``; each must be a PNG of the window's size that is not one colour (a blank
  page). Without Chromium this part is skipped, saying so.

Exit 0 when everything checked passes, 1 otherwise (each problem on its own line).
"""

from __future__ import annotations

import argparse
import shutil
import subprocess
import sys
import tempfile
from pathlib import Path
from urllib.parse import unquote, urlsplit

from lxml import html

#: the browser window (width, height) for the index and for the gallery page, pixels
WINDOW = (1280, 900)
GALLERY_WINDOW = (1280, 2400)
#: the gallery page shown, if it is there (else the first one)
GALLERY_PAGE = "plot_11_beaver_ils_approach.html"
BROWSERS = ("chromium", "chromium-browser", "google-chrome")


def page_ids(page: Path, cache: dict[Path, set[str]]) -> set[str]:
    if page not in cache:
        tree = html.parse(str(page))
        cache[page] = {element.get("id") for element in tree.iter() if isinstance(element.tag, str)
                       and element.get("id")} | {a.get("name") for a in tree.iter("a") if a.get("name")}
    return cache[page]


def broken_links(site: Path) -> list[str]:
    """Every internal link of the built site that leads nowhere, as 'page: link (why)'."""
    problems = []
    ids: dict[Path, set[str]] = {}
    for page in sorted(site.rglob("*.html")):
        tree = html.parse(str(page))
        for element in tree.iter():
            if not isinstance(element.tag, str):
                continue
            for attribute in ("href", "src"):
                link = element.get(attribute)
                if not link:
                    continue
                parts = urlsplit(link)
                if parts.scheme or parts.netloc or link.startswith(("mailto:", "javascript:", "data:")):
                    continue                      # outside the site
                target = page if not parts.path else (page.parent / unquote(parts.path)).resolve()
                if target.is_dir():
                    target = target / "index.html"
                if not target.exists():
                    problems.append(f"{page.relative_to(site)}: {link} (no such file)")
                elif parts.fragment and target.suffix == ".html" and unquote(parts.fragment) not in page_ids(target, ids):
                    problems.append(f"{page.relative_to(site)}: {link} (no such anchor)")
    return problems


def browser() -> str | None:
    return next((shutil.which(name) for name in BROWSERS if shutil.which(name)), None)


def gallery_page(site: Path) -> Path:
    pages = sorted((site / "auto_examples").glob("plot_*.html"))
    if not pages:
        raise SystemExit("check_site: no gallery page in the built site")
    chosen = site / "auto_examples" / GALLERY_PAGE
    return chosen if chosen in pages else pages[0]


def screenshot(chromium: str, page: Path, png: Path, window: tuple[int, int]) -> list[str]:
    """Open the page in headless Chromium and save a screenshot; the problems found."""
    with tempfile.TemporaryDirectory() as profile:
        run = subprocess.run([chromium, "--headless", "--no-sandbox", "--disable-gpu", f"--user-data-dir={profile}",
                              f"--window-size={window[0]},{window[1]}", "--hide-scrollbars",
                              "--virtual-time-budget=5000", f"--screenshot={png}", page.as_uri()],
                             capture_output=True, text=True, timeout=180)
    if run.returncode != 0 or not png.exists():
        return [f"{page.name}: chromium failed (exit {run.returncode}): {run.stderr.strip()[-500:]}"]
    import matplotlib.image

    pixels = matplotlib.image.imread(str(png))
    if pixels.shape[:2] != (window[1], window[0]):
        return [f"{png.name}: {pixels.shape[1]}x{pixels.shape[0]} pixels, not the window's {window[0]}x{window[1]}"]
    if float(pixels[..., :3].std()) < 0.02:
        return [f"{png.name}: the page is blank (one colour)"]
    return []


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("site", type=Path, help="the built HTML folder (docs/_build/html)")
    parser.add_argument("--screenshots", type=Path, default=None,
                        help="where to save index.png and gallery.png (default: SITE/../screenshots)")
    args = parser.parse_args(argv)
    site = args.site.resolve()
    if not (site / "index.html").exists():
        print(f"check_site: {site} has no index.html: build the docs first", file=sys.stderr)
        return 1
    problems = broken_links(site)
    pages = sum(1 for _ in site.rglob("*.html"))
    print(f"links: {pages} pages checked, {len(problems)} broken")
    chromium = browser()
    if chromium is None:
        print("screenshots: skipped: Chromium is not installed (apt-get install chromium)")
    else:
        out = (args.screenshots or site.parent / "screenshots").resolve()
        out.mkdir(parents=True, exist_ok=True)
        for page, name, window in ((site / "index.html", "index.png", WINDOW),
                                   (gallery_page(site), "gallery.png", GALLERY_WINDOW)):
            found = screenshot(chromium, page, out / name, window)
            problems += found
            if not found:
                print(f"screenshot: {page.relative_to(site)} -> {out / name}")
    for problem in problems:
        print(f"check_site: {problem}", file=sys.stderr)
    return 1 if problems else 0


if __name__ == "__main__":
    sys.exit(main())
