from . import constants as constants
from . import wang_schaub as wang_schaub
from ._cavoid import *
from ._cavoid import __version__ as __version__
