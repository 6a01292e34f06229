"""Text to speech for help requests with espeak-ng; never raises, never blocks a step for long.

Modes: ``play`` (speak on the audio device), ``wav`` (write a WAV file with ``espeak-ng -w``),
``off``, and ``auto``: play when an audio device is present, else write a WAV; when the binary is
missing, skip speech with a warning.
"""
from __future__ import annotations

from dataclasses import dataclass
import os
from pathlib import Path
import re
import shutil
import subprocess


@dataclass(frozen=True)
class SpeechResult:
    """What happened to one utterance."""

    mode: str          # play | wav | off | skipped
    ok: bool
    path: str = ''     # the WAV file in wav mode
    warning: str = ''


def audio_device_present() -> bool:
    """True when an ALSA card or a PulseAudio/PipeWire server is reachable."""
    if os.environ.get('PULSE_SERVER'):
        return True
    runtime = os.environ.get('XDG_RUNTIME_DIR', '')
    if runtime and (Path(runtime, 'pulse', 'native').exists() or Path(runtime, 'pipewire-0').exists()):
        return True
    snd = Path('/dev/snd')
    return snd.is_dir() and any(p.name.startswith('pcm') for p in snd.iterdir())


DEFAULT_WAV_DIR = 'log/speech'   # next to the node logs (config/bakebot_executive.yaml speech_wav_dir)


class Speaker:
    """Speaks or records text with espeak-ng."""

    def __init__(self, mode: str = 'auto', wav_dir: str = DEFAULT_WAV_DIR, voice: str = 'en', speed_wpm: int = 160,
                 binary: str = 'espeak-ng', timeout_s: float = 10.0) -> None:
        """Configure; nothing is run here."""
        if mode not in ('auto', 'play', 'wav', 'off'):
            raise ValueError(f"speech mode must be auto|play|wav|off, not {mode!r}")
        self.mode = mode
        self.wav_dir = Path(wav_dir)
        self.voice = voice
        self.speed_wpm = int(speed_wpm)
        self.binary = binary
        self.timeout_s = timeout_s
        self._count = 0

    def resolved_mode(self) -> str:
        """The mode auto stands for on this machine."""
        if self.mode != 'auto':
            return self.mode
        return 'play' if audio_device_present() else 'wav'

    def say(self, text: str, name: str = '') -> SpeechResult:
        """Speak text (or write it to <wav_dir>/<name>.wav); returns what happened, never raises."""
        mode = self.resolved_mode()
        if mode == 'off' or not text.strip():
            return SpeechResult('off', True)
        exe = shutil.which(self.binary)
        if exe is None:
            return SpeechResult('skipped', False, warning=f'{self.binary} not found: speech skipped')
        base = [exe, '-v', self.voice, '-s', str(self.speed_wpm)]
        try:
            if mode == 'play':
                # Fire and forget: the help request must not wait for the audio to finish.
                subprocess.Popen(base + ['--', text], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
                return SpeechResult('play', True)
            self._count += 1
            stem = re.sub(r'[^A-Za-z0-9_.-]+', '_', name) or f'help_{self._count}'
            self.wav_dir.mkdir(parents=True, exist_ok=True)
            path = self.wav_dir / f'{stem}.wav'
            proc = subprocess.run(base + ['-w', str(path), '--', text], stdout=subprocess.DEVNULL,
                                  stderr=subprocess.PIPE, timeout=self.timeout_s, check=False)
            if proc.returncode != 0 or not path.exists() or path.stat().st_size == 0:
                err = proc.stderr.decode(errors='replace').strip().splitlines()
                return SpeechResult('skipped', False, warning='espeak-ng failed: ' + (err[-1] if err else
                                                                                      f'rc {proc.returncode}'))
            return SpeechResult('wav', True, str(path))
        except (OSError, subprocess.SubprocessError) as exc:
            return SpeechResult('skipped', False, warning=f'speech skipped: {exc}')
