from ._cavoid import *
