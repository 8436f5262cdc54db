// The .feat language (LANGUAGE.md sections 1, 2 and 5).
//
// Only the words of LANGUAGE.md section 1 are reserved. Feature kinds and
// analysis directive words are plain identifiers, so `block plate(...)` names a
// feature `plate`; parse.cpp checks the directive words and their modifiers.
// Expressions are written as loops rather than left recursion, so the parser
// recurses only into brackets, whose depth parse.cpp bounds before parsing.
grammar Feat;

// ---------------------------------------------------------------- parser

script : statement* EOF ;

// parseExpression: one expression filling the whole input.
expressionInput : expr EOF ;

statement
  : UNITS ID SEMI                                          # unitsStatement
  | PARAM ID EQUALS expr SEMI                              # paramStatement
  | ID ID LPAREN arguments? RPAREN atClause? SEMI          # featureStatement
  | ATTACH entityRef TO entityRef ALIGNED? SEMI            # attachStatement
  | POSITION entityRef TO entityRef (EQUALS expr)? SEMI    # positionStatement
  | ANALYSIS LBRACE directive* RBRACE                      # analysisStatement
  ;

arguments : argument (COMMA argument)* ;
argument : ID EQUALS expr ;

atClause : AT vector ;
vector : LPAREN expr COMMA expr COMMA expr RPAREN ;

entityRef : ID DOT ID ;

// Generic directive shapes; parse.cpp knows which word takes which shape.
directive
  : ID ID (ID ID (COMMA ID)*)? SEMI               # wordsDirective     // plate F drop DIM; use M for F, G;
  | ID ID expr (ID (entityRef | ID))? SEMI        # valueDirective     // mesh size EXPR [near F | on F.E];
  | ID ID LPAREN arguments? RPAREN SEMI           # argumentsDirective // material M(E = EXPR);
  | ID entityRef (ID (expr | vector))? SEMI       # entityDirective    // load F.E pressure EXPR;
  ;

// Precedence, loosest first: + -, then * /, then unary signs, then ^.
// `^` is right-associative and its exponent may carry signs: 2^-1.
expr : term (ops+=(PLUS | MINUS) term)* ;
term : unary (ops+=(STAR | SLASH) unary)* ;
unary : signs+=(PLUS | MINUS)* power ;
power : primary (CARET exponent)* ;
exponent : signs+=(PLUS | MINUS)* primary ;

primary
  : NUMBER                                        # numberPrimary
  | ID LPAREN (expr (COMMA expr)*)? RPAREN        # callPrimary
  | ID DOT ID                                     # featureParamPrimary
  | ID                                            # paramPrimary
  | LPAREN expr RPAREN                            # parenPrimary
  ;

// ----------------------------------------------------------------- lexer
// Token order sets the order of expected tokens in messages: punctuation first.

SEMI : ';' ;
COMMA : ',' ;
EQUALS : '=' ;
LPAREN : '(' ;
RPAREN : ')' ;
LBRACE : '{' ;
RBRACE : '}' ;
DOT : '.' ;
PLUS : '+' ;
MINUS : '-' ;
STAR : '*' ;
SLASH : '/' ;
CARET : '^' ;

UNITS : 'units' ;
PARAM : 'param' ;
ATTACH : 'attach' ;
POSITION : 'position' ;
TO : 'to' ;
ALIGNED : 'aligned' ;
AT : 'at' ;
ANALYSIS : 'analysis' ;
VIA : 'via' ;  // reserved for the edit commands of LANGUAGE.md 5.3, unused in scripts

ID : [A-Za-z_] [A-Za-z0-9_]* ;
NUMBER : DIGITS ('.' DIGITS)? EXPONENT? | '.' DIGITS EXPONENT? ;
fragment DIGITS : [0-9]+ ;
fragment EXPONENT : [eE] [+-]? DIGITS ;

LINE_COMMENT : ('#' | '//') ~[\r\n]* -> skip ;
BLOCK_COMMENT : '/*' .*? '*/' -> skip ;
WHITESPACE : [ \t\r\n\f\u000B]+ -> skip ;

// Error tokens: the parser never expects them, parse.cpp reports them.
// A comment that cannot contain `*/` and runs to the end of the input.
UNTERMINATED_COMMENT : '/*' (~'*' | '*'+ ~[*/])* '*'* EOF ;
ERROR_CHAR : . ;
