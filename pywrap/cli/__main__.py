import sys

from pywrap.cli import main

sys.exit(main())
