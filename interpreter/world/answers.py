"""Where the robot's answers come from (chapter 5: observing is asking).

Three sources answer the question "IS fact ?": a simulated real world read from a
world file, a script of yes/no answers, and a person at the terminal.  Each
returns True or False; each echoes the answer in the transcript as the person's
line ``>>> yes`` would appear.

An answer that contradicts what the robot has seen is refused: the observer passes
``check``, which gives the refusal for an answer (None to accept it).  A person and a
script are then asked again: the refusal and the question are said once more, and the
next answer is taken.  The real world cannot be asked again (it would answer the same),
so a world that contradicts what was seen is an error.
"""
from typing import Callable, Iterable, List, Optional

from interpreter.lisp.data import Pos
from interpreter.lisp.errors import HairryError, InputDataError
from interpreter.lisp.printer import to_string

# check(value) is None when the answer may go into the model, else the refusal to say.
Check = Optional[Callable[[bool], Optional[str]]]


class EndOfAnswers(HairryError):
    """No more answers: the script ran out, or the person ended input (the goals are left unmet)."""


class AnswersError(InputDataError):
    """A script of answers with a line that is not yes or no (exit 65)."""


YES = ("yes", "y", "t")
NO = ("no", "n", "nil")


def question(fact) -> str:
    """The robot's question about fact, as the transcript shows it: IS (STATE D4-11 OPEN) ?"""
    return f"IS {to_string(fact)} ?"


def refused(fact, value: bool, check: Check, say: Callable[..., None]) -> bool:
    """True when check refuses the answer value; then the refusal and the question are said again."""
    refusal = check(value) if check is not None else None
    if refusal is None:
        return False
    say(refusal)
    say(question(fact))
    return True


def parse_answer(text: str) -> Optional[bool]:
    """True for yes, False for no, None for anything else."""
    word = text.strip().lower()
    if word in YES:
        return True
    if word in NO:
        return False
    return None


class WorldAnswers:
    """Answers read off a simulated real world (interpreter.world.simulator.World)."""

    def __init__(self, world) -> None:
        self.world = world

    def answer(self, fact, say: Callable[[str], None], check: Check = None) -> bool:
        """The world's answer to IS fact ?, echoed as the person's line; WorldError if check refuses it."""
        value = self.world.observe(fact)
        say(">>> " + ("yes" if value else "no"))
        refusal = check(value) if check is not None else None
        if refusal is not None:
            # The world file disagrees with the model built from it and the robot's actions.
            from interpreter.world.simulator import WorldError
            raise WorldError(f"the world file answers {'yes' if value else 'no'} to {question(fact)}: {refusal}")
        return value


class ScriptAnswers:
    """Answers taken in order from a list of yes/no words."""

    def __init__(self, words: Iterable[str], source: str = "<answers>") -> None:
        self.words: List[str] = list(words)
        self.source = source
        self.used = 0       # the words taken, refused ones included
        self.questions = 0  # the questions answered from the script

    def rewind(self) -> None:
        """Start again from the first answer."""
        self.used = self.questions = 0

    @classmethod
    def from_text(cls, text: str, source: str = "<answers>") -> "ScriptAnswers":
        """A script from text: one answer a line; blank lines and ;-comments are skipped."""
        words = []
        for n, line in enumerate(text.splitlines(), 1):
            word = line.split(";", 1)[0].strip()
            if not word:
                continue
            if parse_answer(word) is None:
                raise AnswersError(f"an answer must be yes or no, not {word!r}", Pos(source, n, 1))
            words.append(word)
        return cls(words, source)

    def answer(self, fact, say: Callable[[str], None], check: Check = None) -> bool:
        """The script's next answer, echoed as the person's line; a refused one is passed over."""
        self.questions += 1
        while True:
            if self.used >= len(self.words):
                raise EndOfAnswers(f"the answers in {self.source} ran out at question {self.questions}")
            word = self.words[self.used]
            self.used += 1
            say(">>> " + word.lower())
            value = bool(parse_answer(word))
            if not refused(fact, value, check, say):
                return value


class TerminalAnswers:
    """Answers typed by a person at the prompt ``>>> ``; anything but yes or no is asked again."""

    def __init__(self, read: Callable[[str], str], write: Callable[[str], None]) -> None:
        self.read = read
        self.write = write

    def answer(self, fact, say: Callable[..., None], check: Check = None) -> bool:
        """Read yes or no, asking again after a refused answer; at end of input raise EndOfAnswers."""
        while True:
            try:
                text = self.read(">>> ")
            except EOFError:
                raise EndOfAnswers("end of input while the robot was asking a question") from None
            value = parse_answer(text)
            if value is None:
                self.write("PLEASE ANSWER yes OR no\n")
                continue
            say(">>> " + text.strip().lower(), echo=False)
            if not refused(fact, value, check, say):
                return value
