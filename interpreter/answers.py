"""Where the robot's answers come from (chapter 5: observing is asking).

Three sources answer the question "IS fact ?": a simulated real world read from a
world file, a script of yes/no answers, and a person at the terminal.  Each
returns True or False; each echoes the answer in the transcript as the person's
line ``>>> yes`` would appear.
"""
from typing import Callable, Iterable, List, Optional

from .data import Pos
from .errors import HairryError


class EndOfAnswers(HairryError):
    """No more answers: the script ran out, or the person ended input."""


YES = ("yes", "y", "t")
NO = ("no", "n", "nil")


def parse_answer(text: str) -> Optional[bool]:
    """True for yes, False for no, None for anything else."""
    word = text.strip().lower()
    if word in YES:
        return True
    if word in NO:
        return False
    return None


class WorldAnswers:
    """Answers read off a simulated real world (interpreter.world.World)."""

    def __init__(self, world) -> None:
        self.world = world

    def answer(self, fact, say: Callable[[str], None]) -> bool:
        """The world's answer to IS fact ?, echoed as the person's line."""
        value = self.world.observe(fact)
        say(">>> " + ("yes" if value else "no"))
        return value


class ScriptAnswers:
    """Answers taken in order from a list of yes/no words."""

    def __init__(self, words: Iterable[str], source: str = "<answers>") -> None:
        self.words: List[str] = list(words)
        self.source = source
        self.used = 0

    @classmethod
    def from_text(cls, text: str, source: str = "<answers>") -> "ScriptAnswers":
        """A script from text: one answer a line; blank lines and ;-comments are skipped."""
        words = []
        for n, line in enumerate(text.splitlines(), 1):
            word = line.split(";", 1)[0].strip()
            if not word:
                continue
            if parse_answer(word) is None:
                raise HairryError(f"an answer must be yes or no, not {word!r}", Pos(source, n, 1))
            words.append(word)
        return cls(words, source)

    def answer(self, fact, say: Callable[[str], None]) -> bool:
        """The script's next answer, echoed as the person's line."""
        if self.used >= len(self.words):
            raise EndOfAnswers(f"the answers in {self.source} ran out at question {self.used + 1}")
        word = self.words[self.used]
        self.used += 1
        say(">>> " + word.lower())
        return bool(parse_answer(word))


class TerminalAnswers:
    """Answers typed by a person at the prompt ``>>> ``; anything but yes or no is asked again."""

    def __init__(self, read: Callable[[str], str], write: Callable[[str], None]) -> None:
        self.read = read
        self.write = write

    def answer(self, fact, say: Callable[[str], None]) -> bool:
        """Read yes or no; at end of input raise EndOfAnswers."""
        while True:
            try:
                text = self.read(">>> ")
            except EOFError:
                raise EndOfAnswers("end of input while the robot was asking a question") from None
            value = parse_answer(text)
            if value is not None:
                say(">>> " + text.strip().lower(), echo=False)
                return value
            self.write("PLEASE ANSWER yes OR no\n")
