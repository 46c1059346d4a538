"""Frame sources: an image, a folder of images, an .avi video, or a camera by index; with ground truth.

Ground truth is read from a sidecar JSON of the same name (``a.png`` -> ``a.json`` with ``boxes``,
``video.avi`` -> ``video.json`` with ``frames``), as written by :mod:`masc.vision.synth`.
"""

from __future__ import annotations

import queue
import threading
from collections.abc import Iterator
from dataclasses import dataclass
from pathlib import Path

import cv2
import numpy as np

from masc.core.errors import DeviceError, InputFileError
from masc.vision.synth import read_sidecar

IMAGE_SUFFIXES = (".jpg", ".jpeg", ".bmp", ".png")
VIDEO_SUFFIXES = (".avi",)


@dataclass
class Frame:
    index: int
    image: np.ndarray
    name: str
    truth: list[list[float]] | None


@dataclass
class Source:
    """An opened source: its kind (``image``, ``folder``, ``video``, ``camera``), frames and frame rate."""

    kind: str
    label: str
    fps: float
    frames: Iterator[Frame]
    has_truth: bool


def _read_image(p: Path) -> np.ndarray:
    img = cv2.imread(str(p), cv2.IMREAD_COLOR)
    if img is None:
        raise InputFileError(f"{p}: cannot decode the image (corrupt or not a {p.suffix} file)")
    return img


def _image_frames(paths: list[Path]) -> Iterator[Frame]:
    for i, p in enumerate(paths):
        gt = read_sidecar(p)
        yield Frame(i, _read_image(p), p.name, [list(b) for b in gt["boxes"]] if gt is not None else None)


def _video_frames(
    cap: cv2.VideoCapture,
    label: str,
    truth: list[list[list[float]]] | None,
    expected: int | None = None,
    max_frames: int | None = None,
) -> Iterator[Frame]:
    """Frames of an opened video. With ``expected`` (the count in the file's header), a video that ends
    early (truncated, or a frame that does not decode) is an :class:`InputFileError` naming the frames read
    and expected, so a damaged file is never scored silently against its full ground truth."""
    i = 0
    try:
        while max_frames is None or i < max_frames:
            ok, img = cap.read()
            if not ok:
                break
            t = truth[i] if truth is not None and i < len(truth) else ([] if truth is not None else None)
            yield Frame(i, img, f"{Path(label).stem}#{i}", t)
            i += 1
    finally:
        cap.release()
    want = expected if max_frames is None or expected is None else min(expected, max_frames)
    if want is not None and i < want:
        raise InputFileError(
            f"{label}: read {i} of the {want} frames expected (its header lists {expected}); "
            "the video is truncated or damaged"
        )


def open_source(source: str | Path, max_frames: int | None = None) -> Source:
    """Open ``source``: a path (image, folder of images, .avi) or a camera index such as ``"0"``.

    Raises
    ------
    InputFileError : the path is missing, of an unsupported type, or corrupt
    DeviceError : the camera cannot be opened
    """
    s = str(source)
    if s.isdigit():
        cap = cv2.VideoCapture(int(s))
        if not cap.isOpened():
            raise DeviceError(f"camera {s}: no camera with this index could be opened")
        fps = float(cap.get(cv2.CAP_PROP_FPS) or 0.0) or 30.0
        return Source("camera", f"camera {s}", fps, _video_frames(cap, f"camera{s}", None, None, max_frames), False)
    p = Path(s)
    if not p.exists():
        raise InputFileError(f"{p}: source not found (give an image, a folder of images, an .avi or a camera index)")
    if p.is_dir():
        paths = sorted(q for q in p.iterdir() if q.suffix.lower() in IMAGE_SUFFIXES)
        if not paths:
            raise InputFileError(f"{p}: folder holds no {'/'.join(IMAGE_SUFFIXES)} images")
        has = all(read_sidecar(q) is not None for q in paths)
        return Source("folder", str(p), 0.0, _limit(_image_frames(paths), max_frames), has)
    suffix = p.suffix.lower()
    if suffix in IMAGE_SUFFIXES:
        return Source("image", str(p), 0.0, _image_frames([p]), read_sidecar(p) is not None)
    if suffix in VIDEO_SUFFIXES:
        cap = cv2.VideoCapture(str(p))
        ok = cap.isOpened()
        n = int(cap.get(cv2.CAP_PROP_FRAME_COUNT)) if ok else 0
        if not ok or n <= 0:
            cap.release()
            raise InputFileError(f"{p}: cannot read the video (corrupt, empty or not an .avi file)")
        ok, first = cap.read()
        if not ok or first is None:
            cap.release()
            raise InputFileError(f"{p}: cannot decode the first frame of the video (corrupt file)")
        cap.set(cv2.CAP_PROP_POS_FRAMES, 0)
        gt = read_sidecar(p)
        truth = None
        if gt is not None:
            if "frames" not in gt:
                raise InputFileError(f"{p.with_suffix('.json')}: a video's ground truth needs a 'frames' list")
            truth = [[list(b) for b in fb] for fb in gt["frames"]]
            if len(truth) != n:
                raise InputFileError(
                    f"{p}: the video holds {n} frames but its ground truth {p.with_suffix('.json').name} "
                    f"lists {len(truth)}; they must match"
                )
        fps = float(cap.get(cv2.CAP_PROP_FPS) or 0.0) or float(gt.get("fps", 20.0) if gt else 20.0)
        frames = _video_frames(cap, str(p), truth, n, max_frames)
        return Source("video", str(p), fps, frames, truth is not None)
    raise InputFileError(f"{p}: unsupported source type {p.suffix!r} (jpg, bmp, png, a folder of them, .avi)")


def _limit(it: Iterator[Frame], n: int | None) -> Iterator[Frame]:
    for f in it:
        if n is not None and f.index >= n:
            return
        yield f


_END = object()


def prefetch(frames: Iterator[Frame], depth: int = 2) -> Iterator[Frame]:
    """The frames of ``frames`` in order, decoded ahead by a thread (at most ``depth`` waiting).

    Decoding a 640x480 MJPG frame takes about 1.3 ms of CPU, a third of a tracking step; OpenCV releases
    the interpreter while it decodes, so reading ahead puts the decoding on the second core while the
    detector works on the current frame. From a camera, a frame is at most ``depth`` frames old when the
    detector gets it. An error of the source (a truncated video) is raised here, at the frame where it
    happened; closing this iterator early stops the reader and closes the source.
    """
    if depth < 1:
        raise ValueError(f"depth must be at least 1, got {depth}")
    q: queue.Queue[object] = queue.Queue(maxsize=depth)
    stop = threading.Event()

    def put(item: object) -> bool:
        while not stop.is_set():
            try:
                q.put(item, timeout=0.05)
                return True
            except queue.Full:
                continue
        return False

    def read() -> None:
        try:
            for f in frames:
                if not put(f):
                    break
        except BaseException as err:  # handed to the consumer, raised there
            put(err)
            return
        finally:
            close = getattr(frames, "close", None)
            if close is not None:
                close()
        put(_END)

    reader = threading.Thread(target=read, name="frame-reader", daemon=True)
    reader.start()
    try:
        while True:
            item = q.get()
            if item is _END:
                return
            if isinstance(item, BaseException):
                raise item
            assert isinstance(item, Frame)
            yield item
    finally:
        stop.set()
        reader.join()
